#pragma once
// Effect `pressure_gradient`: F_p = -V_p grad p at each grain (Zhou et al. 2010, J. Fluid Mech.
// 661, 482, set I / model A), grad p the kernel average at the grain after each fluid step. The
// pressure includes the hydrostatic part, so this force carries the buoyancy rho_f V_p g. In
// model A the liquid already feels -alpha grad p, so this force has no separate reaction: with
// the shared weights, liquid and grains together feel -grad p over each cell.
#include "common/Params.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

class PressureGradientForce final : public Effect {
 public:
  static SectionSchema schema();
  PressureGradientForce(const Params&, System&) {}
  std::string_view name() const override { return "pressure_gradient"; }
  bool liquid_side() const override { return true; }
  void cells_to_grains(System& sys) override;
  void add_grain_forces(System& sys) override;
  void reorder(System& sys, const Permutation& p) override;  // the per-grain arrays follow
  GrainForce grain_force() const override {
    return {"force_pressure", "fluid", "pressure-gradient force -V_p grad p on each grain"};
  }

 private:
  std::vector<Vec3> grad_p_;  // at each grain, Pa/m
};

}  // namespace bedshear
