#include "coupling/PressureGradientForce.hpp"

#include "coupling/FluidSample.hpp"

namespace bedshear {

SectionSchema PressureGradientForce::schema() {
  return {"pressure_gradient",
          "Pressure-gradient force -V_p grad p on the grains (includes buoyancy).",
          {},
          {"fluid"}};
}

void PressureGradientForce::cells_to_grains(System& sys) {
  sample_at_grains(sys, sys.fluid->grad_p, grad_p_);
}

void PressureGradientForce::add_grain_forces(System& sys) {
  GrainSet& g = sys.grains;
  if (grad_p_.size() != g.size()) return;
  for (std::size_t i = 0; i < g.size(); ++i) g.force[i] -= g.volume(i) * grad_p_[i];
}

void PressureGradientForce::reorder(System& /*sys*/, const Permutation& p) {
  permute(grad_p_, p);
}

}  // namespace bedshear
