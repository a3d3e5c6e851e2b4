#include "coupling/ViscousForce.hpp"

#include "coupling/FluidSample.hpp"

namespace bedshear {

SectionSchema ViscousForce::schema() {
  return {"viscous_force", "Viscous-stress force V_p div(tau) on the grains.", {}, {"fluid"}};
}

void ViscousForce::after_fluid(System& sys) {
  sample_at_grains(sys, sys.fluid->div_tau, div_tau_);
}

void ViscousForce::add_grain_forces(System& sys) {
  GrainSet& g = sys.grains;
  if (div_tau_.size() != g.size()) return;
  for (std::size_t i = 0; i < g.size(); ++i) g.force[i] += g.volume(i) * div_tau_[i];
}

void ViscousForce::publish(const System& sys, std::vector<Dataset>& out) const {
  const GrainSet& g = sys.grains;
  Dataset d{"grains/viscous_force", "N", {}, {div_tau_.size(), 3}, "V_p div(tau) on each grain"};
  for (std::size_t i = 0; i < div_tau_.size() && i < g.size(); ++i) {
    const Vec3 F = g.volume(i) * div_tau_[i];
    d.data.insert(d.data.end(), {F.x, F.y, F.z});
  }
  out.push_back(std::move(d));
}

}  // namespace bedshear
