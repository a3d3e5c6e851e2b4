#pragma once
// Effect `viscous_force`: F_tau = V_p div(tau) at each grain (Zhou et al. 2010, model A), the
// divergence of the liquid's viscous stress sampled as a kernel average after each fluid step.
// Like the pressure gradient it has no separate reaction: the liquid feels alpha div(tau).
#include "common/Params.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

class ViscousForce final : public Effect {
 public:
  static SectionSchema schema();
  ViscousForce(const Params&, System&) {}
  std::string_view name() const override { return "viscous_force"; }
  bool liquid_side() const override { return true; }
  void cells_to_grains(System& sys) override;
  void hold_grain_forces(System& sys) override;
  void reorder(System& sys, const Permutation& p) override;  // the per-grain arrays follow
  GrainForce grain_force() const override {
    return {"force_viscous", "fluid", "viscous-stress force V_p div(tau) on each grain"};
  }

 private:
  std::vector<Vec3> div_tau_;  // at each grain, Pa/m
};

}  // namespace bedshear
