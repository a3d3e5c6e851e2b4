#pragma once
// The paper's box as a lid-driven duct: steady flow on one mesh, and what the studies compare.
#include "fluid/VansSolver.hpp"

namespace bedshear::verify {

struct DuctBox {
  double L = 0.1, W = 0.04, H = 0.03;  // m
  double U = 0.106;                    // lid, m/s
  double rho = 931, mu = 0.651;
};

struct DuctRun {
  int nx = 1, ny = 0, nz = 0;
  double centre = 0;       // u(W/2, H/2), bilinear from cell centres, m/s
  double centre_line = 0;  // max |u - u_exact| / U along y = W/2 (cell-centre heights)
  double l2 = 0;           // area-weighted L2 error / U over cell centres
  double flow_rate = 0;    // m^3/s
  double bottom_force = 0, lid_force = 0;  // N, x-force of the liquid on the wall
  double max_mass_residual = 0;            // 1/s
  double seconds = 0;                      // wall time of the steady solve
  int steps = 0;                           // pseudo-time steps
  Eigen::VectorXd u;                       // x-velocity at cell centres
};

// Steady Stokes state by large implicit steps (ARKODE ESDIRK, step 100 s) until the update is
// below 1e-9 U.
DuctRun solve_duct(const DuctBox& box, int nx, int ny, int nz);

}  // namespace bedshear::verify
