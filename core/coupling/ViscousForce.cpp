#include "coupling/ViscousForce.hpp"

#include "coupling/FluidSample.hpp"

namespace bedshear {

SectionSchema ViscousForce::schema() {
  return {"viscous_force", "Viscous-stress force V_p div(tau) on the grains.", {}, {"fluid"}};
}

void ViscousForce::cells_to_grains(System& sys) {
  sample_at_grains(sys, &FluidField::div_tau, div_tau_);
}

void ViscousForce::hold_grain_forces(System& sys) {
  GrainSet& g = sys.grains;
  if (div_tau_.size() != g.size()) return;
  for (std::size_t i = 0; i < g.size(); ++i) g.held_force[i] += g.volume(i) * div_tau_[i];
}

void ViscousForce::reorder(System& /*sys*/, const Permutation& p) {
  permute(div_tau_, p);
}

}  // namespace bedshear
