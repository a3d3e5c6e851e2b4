#include "sim/VelocityVerlet.hpp"

#include <cstdint>

namespace bedshear {

void verlet_first_half(System& sys) {
  GrainSet& g = sys.grains;
  const double dt = sys.clock.dt;
  const std::size_t n = g.size();
  g.velocity_estimate.resize(n);
  g.omega_estimate.resize(n);
  // Raw pointers and a local box: see docs/dem.md, "Performance".
  Vec3 *x = g.position.data(), *v = g.velocity.data(), *w = g.omega.data();
  Vec3 *ve = g.velocity_estimate.data(), *we = g.omega_estimate.data();
  const Vec3 *force = g.force.data(), *torque = g.torque.data();
  const double *mass = g.mass.data(), *added = g.added_mass.data(), *inertia = g.inertia.data();
  const std::uint8_t* fixed = g.fixed.data();
  Domain box;  // the box alone, without the lid schedule
  box.lo = sys.domain.lo;
  box.hi = sys.domain.hi;
  for (int a = 0; a < 3; ++a) box.periodic[a] = sys.domain.periodic[a];
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 f = force[i], t = torque[i];
    if (fixed[i]) {  // held or prescribed: v and omega stay; a prescribed grain drifts
      ve[i] = v[i];
      we[i] = w[i];
      if (fixed[i] == GrainSet::kPrescribed) x[i] = box.wrap(x[i] + dt * v[i]);
      continue;
    }
    const Vec3 dv = (0.5 * dt / (mass[i] + added[i])) * f;
    const Vec3 dw = (0.5 * dt / inertia[i]) * t;
    v[i] += dv;
    w[i] += dw;
    ve[i] = v[i] + dv;
    we[i] = w[i] + dw;
    x[i] = box.wrap(x[i] + dt * v[i]);
  }
}

void verlet_second_half(System& sys) {
  GrainSet& g = sys.grains;
  const double dt = sys.clock.dt;
  const std::size_t n = g.size();
  Vec3 *v = g.velocity.data(), *w = g.omega.data();
  const Vec3 *force = g.force.data(), *torque = g.torque.data();
  const double *mass = g.mass.data(), *added = g.added_mass.data(), *inertia = g.inertia.data();
  const std::uint8_t* fixed = g.fixed.data();
  for (std::size_t i = 0; i < n; ++i) {
    if (fixed[i]) continue;
    const double h = 0.5 * dt / (mass[i] + added[i]);
    v[i] += h * force[i];
    w[i] += (0.5 * dt / inertia[i]) * torque[i];
  }
}

}  // namespace bedshear
