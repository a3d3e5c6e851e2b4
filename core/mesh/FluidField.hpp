#pragma once
// The liquid as the coupling sees it: cell-centred fields on the grid, and the exchange terms
// the grains hand back. The solver (core/fluid) owns how it stores and advances its unknowns; after
// each step it refreshes the cell-centred views below. Coupling effects (core/coupling) read the
// views and write alpha and the exchange terms before the next step.
#include <algorithm>
#include <vector>

#include "common/Vec3.hpp"
#include "mesh/Grid.hpp"

namespace bedshear {

struct FluidField {
  Grid grid;
  double density = 0;    // kg/m^3, set by the fluid effect (its schema holds the default)
  double viscosity = 0;  // dynamic, Pa s, likewise
  Vec3 gravity{};        // m/s^2, set when the scene has gravity

  // Written by the coupling (uniform 1 without grains); size grid.cells().
  std::vector<double> alpha;       // void fraction at the new time level
  std::vector<double> alpha_prev;  // at the previous fluid step (for d(alpha)/dt)
  // Drag exchange, per unit volume: f_exch = beta (u - u_p) summed over grains, written as
  // beta * u - beta_up, so the solver treats beta * u implicitly. N s/m^4 and N/m^3.
  std::vector<double> beta;
  std::vector<Vec3> beta_up;
  std::vector<Vec3> explicit_force;  // other exchange force density on the liquid, N/m^3

  // Refreshed by the solver after each step; size grid.cells().
  std::vector<Vec3> u;  // interstitial velocity, m/s
  // Velocity the drag exchange acted on over the last step (the integrator's time average with
  // the projection's correction): the liquid took beta u_exchange - beta_up, to round-off.
  std::vector<Vec3> u_exchange;
  std::vector<Vec3> grad_p;   // pressure gradient (hydrostatic part included), Pa/m
  std::vector<Vec3> div_tau;  // divergence of the viscous stress, Pa/m
  std::vector<Vec3> dudt;     // material derivative Du/Dt, m/s^2

  void allocate() {
    const std::size_t n = grid.cells();
    alpha.assign(n, 1.0);
    alpha_prev.assign(n, 1.0);
    beta.assign(n, 0.0);
    beta_up.assign(n, {});
    explicit_force.assign(n, {});
    u.assign(n, {});
    u_exchange.assign(n, {});
    grad_p.assign(n, {});
    div_tau.assign(n, {});
    dudt.assign(n, {});
  }
  // The exchange terms start every fluid step at zero; the effects then add to them.
  void clear_exchange() {
    std::fill(beta.begin(), beta.end(), 0.0);
    std::fill(beta_up.begin(), beta_up.end(), Vec3{});
    std::fill(explicit_force.begin(), explicit_force.end(), Vec3{});
  }
};

}  // namespace bedshear
