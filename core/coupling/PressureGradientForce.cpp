#include "coupling/PressureGradientForce.hpp"

#include "coupling/FluidSample.hpp"

namespace bedshear {

SectionSchema PressureGradientForce::schema() {
  return {"pressure_gradient",
          "Pressure-gradient force -V_p grad p on the grains (includes buoyancy).",
          {},
          {"fluid"}};
}

void PressureGradientForce::after_fluid(System& sys) {
  sample_at_grains(sys, sys.fluid->grad_p, grad_p_);
}

void PressureGradientForce::add_grain_forces(System& sys) {
  GrainSet& g = sys.grains;
  if (grad_p_.size() != g.size()) return;
  for (std::size_t i = 0; i < g.size(); ++i) g.force[i] -= g.volume(i) * grad_p_[i];
}

void PressureGradientForce::publish(const System& sys, std::vector<Dataset>& out) const {
  const GrainSet& g = sys.grains;
  Dataset d{"grains/pressure_force", "N", {}, {grad_p_.size(), 3}, "-V_p grad p on each grain"};
  for (std::size_t i = 0; i < grad_p_.size() && i < g.size(); ++i) {
    const Vec3 F = -g.volume(i) * grad_p_[i];
    d.data.insert(d.data.end(), {F.x, F.y, F.z});
  }
  out.push_back(std::move(d));
}

}  // namespace bedshear
