#include "scene/Build.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/Error.hpp"
#include "common/ExactInteger.hpp"
#include "io/Snapshot.hpp"
#include "scene/InitialOverlaps.hpp"

namespace bedshear {

namespace {

std::int64_t next_id(const GrainSet& g) {
  std::int64_t next = 0;
  for (auto id : g.id) next = std::max(next, id + 1);
  return next;
}

void add_from_snapshot(const GrainBatch& batch, int species, System& sys, const std::string& at) {
  Snapshot snap;
  try {
    snap = read_snapshot(batch.from_snapshot);
  } catch (const IoError& e) {
    throw InputError(at + " key 'from_snapshot'", e.what(),
                     "give the path of a snapshot file (<run output>/snapshots/NNNNNN.h5)");
  }
  int source = -1;
  for (std::size_t k = 0; k < snap.species_names.size(); ++k)
    if (snap.species_names[k] == batch.species) source = static_cast<int>(k);
  if (source < 0)
    throw InputError(at + " key 'from_snapshot'",
                     "the snapshot has no grains of species '" + batch.species + "'",
                     "name one of the snapshot's species in 'species'");
  std::int64_t id = next_id(sys.grains);
  std::size_t added = 0;
  for (std::size_t i = 0; i < snap.grains.radius.size(); ++i) {
    if (snap.grains.species[i] != source) continue;
    const Vec3 x = sys.domain.wrap(snap.grains.position[i]);
    if (x.z + snap.grains.radius[i] > sys.domain.hi.z) continue;  // above the lid
    sys.grains.add(id++, x, 2 * snap.grains.radius[i], batch.density, species,
                   snap.grains.velocity[i], snap.grains.omega[i]);
    ++added;
  }
  if (added == 0)
    throw InputError(at + " key 'from_snapshot'", "no grain of the snapshot fits in the box",
                     "check the snapshot and the box size");
}

// The batch's grains from `first` on: held ones at rest, the others as the batch says.
void set_motion(const GrainBatch& batch, std::size_t first, GrainSet& g) {
  for (std::size_t i = first; i < g.size(); ++i) {
    const std::size_t k = i - first;
    g.fixed[i] =
        k < batch.fixed_each.size() && batch.fixed_each[k] == 1 ? GrainSet::kHeld : batch.motion;
    if (g.fixed[i] == GrainSet::kHeld) g.velocity[i] = g.omega[i] = {};
  }
}

void place_grains(const Scene& scene, System& sys) {
  for (std::size_t b = 0; b < scene.batches.size(); ++b) {
    const GrainBatch& batch = scene.batches[b];
    const int sp = scene.batch_species[b];
    const std::string at = fmt::format("{}: [[grains]] #{}", scene.file, b + 1);
    const std::size_t first = sys.grains.size();
    if (!batch.from_snapshot.empty()) {
      add_from_snapshot(batch, sp, sys, at);
    } else if (batch.positions.empty()) {
      generate_batch(batch, sp, sys.domain.lo, sys.domain.hi, sys.domain.periodic, at, sys.grains);
    } else {
      std::int64_t next = next_id(sys.grains);
      for (std::size_t i = 0; i < batch.positions.size(); ++i)
        sys.grains.add(next++, batch.positions[i], batch.diameters[i], batch.density, sp,
                       batch.velocities.empty() ? Vec3{} : batch.velocities[i],
                       batch.omegas.empty() ? Vec3{} : batch.omegas[i]);
    }
    set_motion(batch, first, sys.grains);
  }
}

}  // namespace

std::unique_ptr<Simulation> build_simulation(const Scene& scene, const EffectRegistry& registry,
                                             std::vector<std::string>& warnings) {
  System sys;
  sys.domain = scene.domain;
  sys.materials = scene.materials;
  sys.species = scene.species;
  sys.clock.dt = scene.run.dt;
  sys.clock.coupling_interval = scene.run.coupling_interval;
  place_grains(scene, sys);
  check_initial_overlaps(sys, scene.has_effect("contacts"), scene.has_effect("walls"),
                         scene.file + ": [[grains]]");

  std::vector<std::unique_ptr<Effect>> effects;
  for (const auto& cfg : scene.effects) {
    const EffectEntry* entry = registry.find(cfg.name);
    if (!entry) throw Error("effect '" + cfg.name + "' vanished from the registry");
    try {
      effects.push_back(entry->make(cfg.params, sys));
    } catch (const InputError& e) {
      // Effects name their key; the scene adds the file and the table.
      throw InputError(
          scene.file + (entry->probe ? ": [probes." : ": [effects.") + cfg.name + "] " + e.where(),
          e.problem(), e.remedy());
    }
  }
  auto sim = std::make_unique<Simulation>(std::move(sys), std::move(effects));
  for (const auto& cfg : scene.effects) {
    const Effect* e = sim->find(cfg.name);  // the simulation keeps its own order
    if (!e) throw Error("effect '" + cfg.name + "' was built under another name");
    try {
      e->validate(sim->system());
      for (const std::string& a : e->advice(sim->system()))
        warnings.push_back("[effects." + cfg.name + "] " + a);
    } catch (const InputError& err) {
      const bool probe = registry.find(cfg.name)->probe;
      throw InputError(
          scene.file + (probe ? ": [probes." : ": [effects.") + cfg.name + "] " + err.where(),
          err.problem(), err.remedy());
    }
  }

  const StepLimit lim = sim->step_limit();
  const double dt = scene.run.dt;
  // Inputs at the edge of double precision overflow the bound to inf, NaN or 0.
  if (std::isnan(lim.refuse) || std::isnan(lim.warn) || !(lim.warn > 0) || !(lim.refuse > 0) ||
      (std::isfinite(lim.warn) && !std::isfinite(lim.refuse)))
    throw InputError(scene.file + ": [[materials]]",
                     fmt::format("the stability bound of the time step is not a number one can "
                                 "step with (recommended {:g} s, unstable above {:g} s: {})",
                                 lim.warn, lim.refuse, lim.reason),
                     "give physical values: youngs_modulus, density and the diameters of real "
                     "grains, poisson_ratio in (-1, 0.5), [effects.walls] max_impact_speed "
                     "below the grains' speed of sound");
  if (dt > lim.refuse)
    throw InputError(
        scene.file + ": [run] key 'dt'",
        fmt::format("dt = {:g} s is above the stability bound {:g} s ({})", dt, lim.refuse,
                    lim.reason),
        fmt::format("choose dt <= {:.3g} s (recommended <= {:.3g} s)", lim.refuse, lim.warn));
  const double fluid_dt = scene.run.dt * scene.run.coupling_interval;
  if (fluid_dt > scene.run.end_time * (1 + 1e-12))
    throw InputError(scene.file + ": [run] key 'coupling_interval'",
                     fmt::format("the step coupling_interval x dt = {} x {:g} s = {:g} s is "
                                 "longer than the run (end_time = {:g} s): it would run to {:g} s",
                                 scene.run.coupling_interval, scene.run.dt, fluid_dt,
                                 scene.run.end_time, fluid_dt),
                     fmt::format("choose coupling_interval <= {:.0f}, or a later end_time",
                                 std::max(1.0, std::floor(scene.run.end_time / scene.run.dt))));
  // The clock counts DEM steps and takes t = step x dt, exact while the count stays below 2^53
  // (the integers a double holds); a run of more steps would not end on any machine either.
  const double steps = scene.run.end_time / dt;
  if (!(steps <= kExactIntegers))
    throw InputError(scene.file + ": [run] key 'end_time'",
                     fmt::format("the run is end_time / dt = {:g} s / {:g} s = {:.3g} DEM steps, "
                                 "more than the clock counts exactly (2^53 = {:.3g})",
                                 scene.run.end_time, dt, steps, kExactIntegers),
                     fmt::format("choose end_time <= {:.3g} s (or --end-time), or a larger dt",
                                 kExactIntegers * dt));
  if (dt > lim.warn)
    warnings.push_back(
        fmt::format("[run] dt = {:g} s is above the recommended {:g} s ({}): "
                    "results lose accuracy",
                    dt, lim.warn, lim.reason));
  return sim;
}

}  // namespace bedshear
