#pragma once
// The time loop: fluid steps, each followed by `coupling_interval` DEM steps. It iterates over
// the scene's effects and observers and knows no model by name.
#include <functional>
#include <memory>
#include <vector>

#include "sim/CostProfile.hpp"
#include "sim/Effect.hpp"
#include "sim/Observer.hpp"

namespace bedshear {

class Simulation {
 public:
  // Effects are kept in name order, the order of every phase (Effect.hpp).
  Simulation(System system, std::vector<std::unique_ptr<Effect>> effects);

  // Calls setup on every effect and evaluates the forces of the initial state.
  void initialise();
  // After the state was restored from a checkpoint: setup only, forces come from the checkpoint.
  void resume();
  bool initialised() const { return initialised_; }
  // One fluid step and its DEM sub-steps. `keep_contact_forces`: its last DEM step keeps each
  // contact's force for a snapshot or checkpoint (only the state after a step() can be read,
  // so its other DEM steps never do); false leaves the forces of the last step that kept them,
  // and publishing the contacts after it is refused.
  void step(bool keep_contact_forces = true);
  // Steps until `end_time` (inclusive within half a DEM step) or `max_steps` fluid steps,
  // calling observers after every fluid step. Its steps keep the contact forces where they
  // record the grain forces: before an observation that asks for them, and the last.
  void run(double end_time, long long max_steps, const std::vector<Observer*>& observers);

  System& system() { return sys_; }
  const System& system() const { return sys_; }
  const std::vector<std::unique_ptr<Effect>>& effects() const { return effects_; }
  std::vector<std::unique_ptr<Effect>>& effects() { return effects_; }
  Effect* find(std::string_view name) const;

  // Grain order: on (the default), the grains are put in the order an effect asks for after each
  // DEM step (the contacts' spatial order, dem/SpatialOrder.hpp); off, they stay as built.
  void set_grain_order(bool on) { keep_order_ = on; }
  // Puts the grains, every effect's per-grain state and the force record in the order `p`.
  void reorder(const Permutation& p);
  long long reorders() const { return reorders_; }  // permutations applied so far

  // The tightest step limits over all effects.
  StepLimit step_limit() const;

  // Times every phase of every effect from now on (a few clock reads per effect and DEM step:
  // off by default, so that the verification cases' costs are the physics' alone).
  void set_profiling(bool on);
  const CostProfile& cost() const { return cost_; }

  // What each effect added to each grain at the last recorded force evaluation: the initial
  // one, the last DEM step of the fluid steps that an observer asked for and of a run's last
  // fluid step (the difference of the total force across the effect, so the physics is the same
  // with or without the record). Restored from checkpoints.
  struct RecordedForce {
    GrainForce what;
    std::vector<Vec3> force;  // N, per grain
  };
  const std::vector<RecordedForce>& grain_forces() const { return recorded_; }
  std::vector<RecordedForce>& grain_forces() { return recorded_; }

 private:
  void compute_grain_forces(bool record);  // adds every effect's forces to cleared ones
  void keep_grain_order();                 // applies the order an effect asks for
  void fluid_step(bool advance);           // the fluid phases; without `advance`, no solve
  void hold_grain_forces(bool record);     // the held forces; `record`: each effect's share
  void sync_profile();
  template <class F>
  void timed(double& total, F&& f);
  System sys_;
  std::vector<std::unique_ptr<Effect>> effects_;
  bool initialised_ = false;
  bool record_next_ = false;  // record the forces of the next fluid step's last DEM step
  std::vector<RecordedForce> recorded_;
  std::vector<std::vector<Vec3>> held_parts_;  // by effect: its held force, when recorded
  bool profiling_ = false;
  bool keep_order_ = true;
  long long reorders_ = 0;
  CostProfile cost_;
};

}  // namespace bedshear
