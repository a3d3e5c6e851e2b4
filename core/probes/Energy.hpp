#pragma once
// Probe `energy`: the grains' energy budget. Kinetic (translational + rotational) of the moving
// grains, elastic as the contacts store it (Hertz 8/15 E* sqrt(R*) d^(5/2) and the tangential
// spring S_t |xi|^2 / 2, walls included), dissipated as the contacts' bookkeeping accumulates it
// (damping, friction slip, the spring's stepwise loading, rolling resistance:
// dem/ContactEnergy.hpp), the work done on the grains by gravity (m g . displacement), the lid
// (its contact forces times its velocity), every other force (the liquid's, with the virtual
// mass's implicit part) and the holding of held and prescribed grains, and what the tangential
// springs gain as their stiffness follows the overlap (the incremental spring is not
// conservative). Then
//   kinetic + elastic + dissipated - work_gravity - work_lid - work_liquid - work_held - stiffening
// stays at its value at the first force evaluation up to the integrator's error. Rates are
// weighted as velocity Verlet applies the forces (see WallForce.hpp): the first and the latest
// evaluation count half a step, every other one a whole step; per-step terms count per step.
#include <vector>

#include "common/Params.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

class Energy final : public Effect {
 public:
  static SectionSchema schema();
  Energy(const Params&, System& sys);
  std::string_view name() const override { return "energy"; }
  void setup(System& sys) override;
  void grain_forces_added(System& sys) override;
  void reorder(System& sys, const Permutation& p) override;  // x_prev_ follows the grains
  void probe(const System& sys, std::map<std::string, double>& out) const override;
  void save(StateWriter& w) const override;
  void load(const StateReader& r) override;

 private:
  // Work rates of one evaluation, W: damping, rolling, lid, liquid, held.
  struct Rates {
    double damping = 0, rolling = 0, lid = 0, liquid = 0, held = 0;
  };
  Rates latest_;               // of the latest evaluation
  Rates total_;                // accumulated at the evaluations' weights, J
  double friction_ = 0;        // J
  double stiffening_ = 0;      // J
  double spring_step_ = 0;     // J
  double work_gravity_ = 0;    // J
  double elastic_normal_ = 0;  // at the latest evaluation, J
  double elastic_tangential_ = 0;
  double first_weight_ = 0.5;  // weight of the next evaluation (half for the first of a run)
  std::vector<Vec3> x_prev_;   // positions at the latest evaluation (gravity's work)
};

}  // namespace bedshear
