#include "sim/Integrator.hpp"

namespace bedshear {

void verlet_first_half(System& sys) {
  GrainSet& g = sys.grains;
  const double dt = sys.clock.dt;
  g.velocity_estimate.resize(g.size());
  g.omega_estimate.resize(g.size());
  // The force is cleared here, where it is read anyway, rather than in a pass of its own.
  for (std::size_t i = 0; i < g.size(); ++i) {
    const Vec3 f = g.force[i], t = g.torque[i];
    g.force[i] = {};
    g.torque[i] = {};
    if (g.fixed[i]) {
      g.velocity_estimate[i] = g.velocity[i];
      g.omega_estimate[i] = g.omega[i];
      continue;
    }
    const Vec3 dv = (0.5 * dt / (g.mass[i] + g.added_mass[i])) * f;
    const Vec3 dw = (0.5 * dt / g.inertia[i]) * t;
    g.velocity[i] += dv;
    g.omega[i] += dw;
    g.velocity_estimate[i] = g.velocity[i] + dv;
    g.omega_estimate[i] = g.omega[i] + dw;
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
