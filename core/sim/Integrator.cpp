#include "sim/Integrator.hpp"

namespace bedshear {

void verlet_first_half(System& sys) {
  GrainSet& g = sys.grains;
  const double dt = sys.clock.dt;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g.fixed[i]) continue;
    const double h = 0.5 * dt / (g.mass[i] + g.added_mass[i]);
    g.velocity[i] += h * g.force[i];
    g.omega[i] += (0.5 * dt / g.inertia[i]) * g.torque[i];
    g.position[i] = sys.domain.wrap(g.position[i] + dt * g.velocity[i]);
  }
}

void verlet_second_half(System& sys) {
  GrainSet& g = sys.grains;
  const double dt = sys.clock.dt;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g.fixed[i]) continue;
    const double h = 0.5 * dt / (g.mass[i] + g.added_mass[i]);
    g.velocity[i] += h * g.force[i];
    g.omega[i] += (0.5 * dt / g.inertia[i]) * g.torque[i];
  }
}

}  // namespace bedshear
