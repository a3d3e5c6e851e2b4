#include "verification/coupling/MomentumBudget.hpp"

#include <cmath>
#include <map>
#include <string>

#include "coupling/Drag.hpp"
#include "coupling/PressureGradientForce.hpp"
#include "coupling/VirtualMass.hpp"
#include "fluid/FluidEffect.hpp"
#include "sim/Simulation.hpp"

namespace bedshear::verify {

double liquid_momentum_x(FluidEffect& fe, const FluidField& f) {
  const Eigen::VectorXd& u = fe.solver().velocity();
  const Grid& g = f.grid;
  double p = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const int im = (i + g.nx - 1) % g.nx;
        const double a = 0.5 * (f.alpha[g.index(i, j, k)] + f.alpha[g.index(im, j, k)]);
        const long face = fe.solver().operators().lay.face(0, {i, j, k});
        p += f.density * a * g.volume(k) * u[face];
      }
  return p;
}

MomentumBudget::MomentumBudget(Simulation& sim, const Vec3& g)
    : sim_(sim), g_(g), all_axes_(!sim.system().fluid) {
  for (double m : sim.system().grains.mass) mass_ += m;
  t0_ = sim.system().clock.time;
  total0_ = total();
  contacts0_ = wall_contacts();
}

Vec3 MomentumBudget::total() const {
  const System& s = sim_.system();
  const GrainSet& gs = s.grains;
  std::vector<Vec3> vs(gs.size());
  Vec3 p;
  for (std::size_t i = 0; i < gs.size(); ++i) {
    vs[i] = gs.velocity[i] + (0.5 * s.clock.dt / (gs.mass[i] + gs.added_mass[i])) * gs.force[i];
    p += gs.mass[i] * vs[i];
  }
  if (auto* drag = dynamic_cast<Drag*>(sim_.find("drag"))) p -= drag->pending_impulse(s);
  if (auto* vm = dynamic_cast<VirtualMass*>(sim_.find("virtual_mass")))
    p -= vm->pending_impulse(s, vs);
  // Its z part is given to nobody (the walls hold the pressure along z): only x and y pend.
  if (auto* pg = dynamic_cast<PressureGradientForce*>(sim_.find("pressure_gradient"))) {
    const Vec3 j = pg->pending_impulse(s);
    p.x -= j.x;
    p.y -= j.y;
  }
  if (auto* fe = dynamic_cast<FluidEffect*>(sim_.find("fluid")))
    p.x += liquid_momentum_x(*fe, *s.fluid);
  return p;
}

Vec3 MomentumBudget::wall_contacts() const {
  const Effect* w = sim_.find("wall_force");
  if (!w) return {};
  std::map<std::string, double> out;
  w->probe(sim_.system(), out);
  const char* xyz[3] = {"x", "y", "z"};
  const double half = 0.5 * sim_.system().clock.dt;
  Vec3 c;
  for (const char* name : {"x_low", "x_high", "y_low", "y_high", "floor", "lid"}) {
    const std::string at = std::string("wall_force/") + name + "/";
    for (int a = 0; a < 3; ++a) {
      const auto i = out.find(at + "impulse_" + xyz[a]);
      if (i != out.end()) c[a] += i->second + half * out.at(at + xyz[a]);
    }
  }
  return c;
}

void MomentumBudget::after_fluid_step() {
  const System& s = sim_.system();
  if (auto* fe = dynamic_cast<FluidEffect*>(sim_.find("fluid"))) {
    // The shear the integrator applied over the step: at its mean velocity.
    const VansSolver& sv = fe->solver();
    liquid_shear_ -= (sv.bottom_force_x(sv.mean_velocity()) +
                      sv.lid_force_x(sv.mean_velocity(), sv.mean_lid_velocity())) *
                     s.clock.fluid_dt();
  }
  Vec3 moved;
  for (std::size_t i = 0; i < s.grains.size(); ++i)
    for (int a = 0; a < 3; ++a) moved[a] += s.grains.mass[i] * std::abs(s.grains.velocity[i][a]);
  const Vec3 c = wall_contacts() - contacts0_;
  for (int a = 0; a < 3; ++a) {
    moved[a] += std::abs(c[a]) + mass_ * std::abs(g_[a]) * (s.clock.time - t0_);
    scale_[a] = std::max(scale_[a], moved[a]);
  }
  if (auto* fe = dynamic_cast<FluidEffect*>(sim_.find("fluid")))
    scale_.x = std::max(
        scale_.x, moved.x + std::abs(liquid_momentum_x(*fe, *s.fluid)) + std::abs(liquid_shear_));
}

Vec3 MomentumBudget::residual() const {
  const double t = sim_.system().clock.time - t0_;
  Vec3 external = mass_ * t * g_ - (wall_contacts() - contacts0_);
  external.x += liquid_shear_;
  return total() - total0_ - external;
}

}  // namespace bedshear::verify
