#pragma once
// The contract between the time loop and the physics. A scene names its effects; only those are
// built, and the loop calls each phase on every effect, knowing none by name.
//
// The phases run in this declared order; each phase runs on every effect before the next starts.
// One fluid step (every coupling interval):
//   grains_to_cells    what the cells hold from the grains (void fraction)
//   (the loop zeroes the exchange terms beta, beta_up, explicit_force)
//   add_exchange       add to the exchange terms (drag, virtual-mass reaction); reads alpha
//   advance_fluid      the liquid solver
//   fluid_advanced     bookkeeping of the fluid step just taken (impulses given, pending terms)
//   cells_to_grains    sample the new fluid fields at the grains
//   (the loop zeroes the held forces, GrainSet::held_force)
//   hold_grain_forces  add the part of the grain force that stays the same over the fluid step
// then `coupling_interval` DEM steps, each:
//   integrator first half (kick + drift), wrap periodic positions, set the forces to the held
//   ones
//   add_grain_forces   every effect adds its force
//   grain_forces_added the forces of the step are complete (probes read them)
//   integrator second half (kick)
//   grain order: a new order an effect asks for (wanted_order) is applied to every effect
// Within a phase no effect reads what another writes in that phase: each writes its own state
// or adds into shared sums. The loop runs the effects of a phase in name order, so that those
// sums round the same whatever order the registry or the scene lists the effects in.
// Scenes without grains or without a fluid skip the phases that have nothing to act on.
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "grains/Permutation.hpp"
#include "sim/Archive.hpp"
#include "sim/System.hpp"

namespace bedshear {

struct StepLimit {
  double warn = std::numeric_limits<double>::infinity();    // s
  double refuse = std::numeric_limits<double>::infinity();  // s
  std::string reason;  // e.g. "20 % of the Rayleigh time of the smallest grain (d = 1.8 mm)"
};

// The force an effect adds to each grain, as snapshots name it: `grains/<name>`, summed with
// the others of its `group` ("contact": F_c, "fluid": F_fp) when the group is not empty.
struct GrainForce {
  std::string name;  // e.g. "force_drag"; empty: the effect adds no grain force
  std::string group;
  std::string doc;
};

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string_view name() const = 0;
  // The liquid or its coupling to the grains (for the cost split of CostProfile).
  virtual bool liquid_side() const { return false; }

  // After every effect is built and before the first step (also after a restart).
  virtual void setup(System&) {}

  virtual void grains_to_cells(System&) {}
  virtual void add_exchange(System&) {}
  virtual void advance_fluid(System&, double /*dt*/) {}
  virtual void fluid_advanced(System&, double /*dt*/) {}
  virtual void cells_to_grains(System&) {}
  // Adds into sys.grains.held_force the force that is the same at every DEM step until the next
  // fluid step (e.g. -V_p grad p): each step starts from it instead of from zero, so it costs one
  // pass per fluid step, not one per DEM step. It is part of what grain_force() records.
  virtual void hold_grain_forces(System&) {}
  virtual void add_grain_forces(System&) {}
  virtual void grain_forces_added(System&) {}

  // The DEM step this effect tolerates: above `warn` the run is accurate no more (e.g. 20 % of
  // the Rayleigh time), above `refuse` it is unstable and the scene is refused.
  virtual StepLimit step_limit(const System&) const { return {}; }
  // Checks against the whole built system, once, when a scene is built (after every effect is
  // constructed, so no effect relies on another's construction); throws InputError naming a key.
  virtual void validate(const System&) const {}
  // What a scene should know before it runs but may run with (once, after validate): each
  // sentence names the effect's key and what to change.
  virtual std::vector<std::string> advice(const System&) const { return {}; }

  // What add_grain_forces adds, for the per-grain force record (Simulation::grain_forces).
  virtual GrainForce grain_force() const { return {}; }
  // Completes the recorded force `f` (what add_grain_forces added) with what the effect applies
  // implicitly, once every effect has added its forces (the added mass of the virtual mass).
  virtual void complete_grain_force(const System&, std::vector<Vec3>& /*f*/) const {}

  // Grain order (Simulation::keep_grain_order): after every DEM step each effect may ask for the
  // grains to be stored in a new order (the contacts do after rebuilding their neighbour list);
  // the loop applies a non-empty answer to System::grains and hands it to reorder() on every
  // effect, whose per-grain private state must follow it.
  virtual Permutation wanted_order(const System&) { return {}; }
  virtual void reorder(System&, const Permutation&) {}

  // Scalars for the time series (e.g. "contacts/count", "fluid/max_mass_residual").
  virtual void probe(const System&, std::map<std::string, double>&) const {}
  // Arrays for snapshots (e.g. contact list, fluid fields).
  virtual void publish(const System&, std::vector<Dataset>&) const {}

  // Exact private state for checkpoints. load() must restore everything that influences later
  // steps (histories, caches sampled at the last fluid step): after a restart the loop calls
  // setup() again but evaluates neither the fluid phases nor the grain forces before stepping.
  virtual void save(StateWriter&) const {}
  virtual void load(const StateReader&) {}
};

}  // namespace bedshear
