#pragma once
// The discrete operators of the staggered grid, assembled once as Eigen sparse matrices.
// Finite volumes on the MAC control volume of each face; walls by half-cell fluxes to the wall
// value (no-slip, the lid moving in +x); periodic x (and y when the grid says so).
//   viscous:     nu lap(u) ~ -(nu / V) (K u - U_lid lid_K),   K symmetric positive semi-definite
//   divergence:  D (cells x faces) = sum of outward face fluxes (areas), so D u / V_cell = div u
//   gradient:    G = -V^{-1} D^T (faces x cells), (p+ - p-) / gap
//   convection:  (u.grad) u_a = sum_b (I_b u) * (Dx_b u + U_lid lid_D[b]), central differences
#include <array>

#include "fluid/MacLayout.hpp"
#include "fluid/PeriodicXSolver.hpp"

namespace bedshear {

struct MacOperators {
  explicit MacOperators(const Grid& g);

  MacLayout lay;
  Eigen::VectorXd volume;           // MAC control volume of each velocity unknown
  Eigen::VectorXd cell_volume;      // cell volumes
  SpMat K;                          // viscous stiffness (x-invariant, block diagonal per component)
  Eigen::VectorXd lid_K;            // K-side contribution of a unit lid velocity
  SpMat D, G;                       // divergence (with areas) and gradient
  SpMat to_faces;                   // average of the two cells either side of each face
  std::array<SpMat, 3> to_centres;  // velocity component a at cell centres
  // Cell fields to the faces as the adjoint of to_centres in the volume-weighted inner product,
  // sum_f V_f (from_centres c)_f u_f = sum_c V_c c_c (to_centres u)_c for every face field u:
  // what the liquid takes on its faces is what the grains see at the centres (exchange terms).
  SpMat from_centres;
  std::array<SpMat, 3> grad_to_centres;  // face gradients to centres (one-sided at walls)
  std::array<SpMat, 3> advecting;        // I_b: velocity b at every unknown
  std::array<SpMat, 3> derivative;       // Dx_b: d(u_a)/dx_b at every unknown
  std::array<Eigen::VectorXd, 3> lid_D;  // its lid part per unit lid velocity

  // Component a's block of a velocity-sized vector.
  Eigen::Index begin(int a) const { return static_cast<Eigen::Index>(lay.offset[a]); }
  Eigen::Index length(int a) const { return static_cast<Eigen::Index>(lay.block(a)); }
  // The x-average of each line of each component block of a velocity-sized v, spread back over
  // the line: what the periodic-x solver can take exactly.
  Eigen::VectorXd x_average(const Eigen::VectorXd& v) const;
};

}  // namespace bedshear
