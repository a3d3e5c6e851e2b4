#pragma once
// Effect `virtual_mass`: F_vm = C rho_f V_p (Du_f/Dt - dv_p/dt), C = 0.5 for a sphere (e.g.
// Crowe, Schwarzkopf, Sommerfeld & Tsuji, "Multiphase Flows with Droplets and Particles", 2nd ed.,
// CRC 2011, section 4.3).
//
// The -C rho_f V_p dv_p/dt part is taken implicitly: it is the added mass m_a = C rho_f V_p in the
// grain's inertia (GrainSet::added_mass), so grains lighter than the liquid stay stable (explicitly
// they are not once m_a > m). The C rho_f V_p Du_f/Dt part is an explicit force with Du_f/Dt the
// kernel average at the grain. The reaction, -F_vm over each fluid interval (the explicit part
// as applied, the implicit part from the grain's actual velocity change), goes to the liquid in
// the next fluid step through explicit_force, spread with the shared weights.
#include "common/Params.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

class VirtualMass final : public Effect {
 public:
  static SectionSchema schema();
  VirtualMass(const Params& p, System& sys);
  std::string_view name() const override { return "virtual_mass"; }
  bool liquid_side() const override { return true; }
  void setup(System& sys) override;
  void add_exchange(System& sys) override;
  void fluid_advanced(System& sys, double dt) override;
  void cells_to_grains(System& sys) override;
  void hold_grain_forces(System& sys) override;              // C rho_f V_p Du_f/Dt
  void add_grain_forces(System& sys) override;               // counts the time it was applied
  void reorder(System& sys, const Permutation& p) override;  // the per-grain arrays follow
  GrainForce grain_force() const override {
    return {"force_virtual_mass", "fluid",
            "virtual-mass force C rho_f V_p (Du_f/Dt - dv_p/dt), the implicit part included"};
  }
  void complete_grain_force(const System& sys, std::vector<Vec3>& f) const override;
  void save(StateWriter& w) const override;
  void load(const StateReader& r) override;

  // Impulse given to the grains that the liquid has not yet taken back, N s, with `v` the grain
  // velocities to count the implicit part up to (for checks).
  Vec3 pending_impulse(const System& sys, const std::vector<Vec3>& v) const;

 private:
  void set_added_mass(System& sys);
  double c_;
  bool two_way_;
  std::vector<Vec3> dudt_;     // Du_f/Dt at each grain, m/s^2
  std::vector<Vec3> vref_;     // grain velocity at the last fluid step, m/s
  std::vector<Vec3> pending_;  // reaction owed to the liquid, N s
  // Time the held Du_f/Dt was applied since then, s (the first evaluation of a run counts half:
  // Verlet applies it half): each grain got m_a held_time_ Du_f/Dt.
  double held_time_ = 0;
  double eval_weight_ = 0.5;
};

}  // namespace bedshear
