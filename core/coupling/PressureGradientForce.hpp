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
  // Asks the drag for the return flow's pressure part (CouplingState::return_flow_pressure).
  PressureGradientForce(const Params&, System& sys);
  std::string_view name() const override { return "pressure_gradient"; }
  bool liquid_side() const override { return true; }
  void add_exchange(System& sys) override;
  void fluid_advanced(System& sys, double dt) override;
  void cells_to_grains(System& sys) override;
  void hold_grain_forces(System& sys) override;  // -V_p grad p
  // The return flow's answer is applied by the drag's pass over the grains (ReturnFlow); the
  // record gives it to this force.
  void complete_grain_force(const System& sys, std::vector<Vec3>& f) const override;
  void reorder(System& sys, const Permutation& p) override;  // grad p at the grains follows
  void probe(const System& sys, std::map<std::string, double>& out) const override;
  void save(StateWriter& w) const override;
  void load(const StateReader& r) override;
  // The return flow's impulse given to the grains that the liquid has not yet taken, N s.
  Vec3 pending_impulse(const System& sys) const;
  GrainForce grain_force() const override {
    return {"force_pressure", "fluid", "pressure-gradient force -V_p grad p on each grain"};
  }

 private:
  std::vector<Vec3> grad_p_;   // at each grain, Pa/m
  double given_z_ = 0;         // z impulse of the return flow's answer over the finished steps, N s
  double given_liquid_z_ = 0;  // the z impulse handed to the liquid over the finished steps, N s
};

}  // namespace bedshear
