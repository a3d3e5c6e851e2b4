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
  void add_exchange(System& sys) override;
  void fluid_advanced(System& sys, double dt) override;
  void cells_to_grains(System& sys) override;
  void hold_grain_forces(System& sys) override;              // -V_p grad p
  void add_grain_forces(System& sys) override;               // the return flow's answer
  void reorder(System& sys, const Permutation& p) override;  // the per-grain arrays follow
  void probe(const System& sys, std::map<std::string, double>& out) const override;
  void save(StateWriter& w) const override;
  void load(const StateReader& r) override;
  // The return flow's impulse given to the grains that the liquid has not yet taken, N s.
  Vec3 pending_impulse() const { return impulse_; }
  GrainForce grain_force() const override {
    return {"force_pressure", "fluid", "pressure-gradient force -V_p grad p on each grain"};
  }

 private:
  std::vector<Vec3> grad_p_;      // at each grain, Pa/m
  std::vector<double> kr_;        // the return flow's pressure answer, N s/m (empty: lagged)
  std::vector<Vec3> vref_;        // the velocity it answers from, m/s
  std::vector<Vec3> vsum_;        // sum of the grains' velocities over this interval, m/s
  std::vector<double> kl_;        // the return flow's drag coefficient, N s/m (empty: lagged)
  std::vector<double> liquid_z_;  // that drag's z impulse owed to the liquid, N s
  long long vcount_ = 0;          // evaluations in vsum_
  Vec3 impulse_;                  // of that answer since the last fluid step, N s
  double eval_weight_ = 0.5;      // the first force evaluation of a run is half-applied by Verlet
  double given_z_ = 0;            // z impulse of that answer over the finished fluid steps, N s
  double given_liquid_z_ = 0;     // liquid_z_ over the finished fluid steps, N s
};

}  // namespace bedshear
