#include "scene/Build.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/Error.hpp"

namespace bedshear {

namespace {

void place_grains(const Scene& scene, System& sys) {
  for (std::size_t b = 0; b < scene.batches.size(); ++b) {
    const GrainBatch& batch = scene.batches[b];
    const int sp = scene.batch_species[b];
    const std::string at = fmt::format("{}: [[grains]] #{}", scene.file, b + 1);
    if (batch.positions.empty()) {
      generate_batch(batch, sp, sys.domain.lo, sys.domain.hi, sys.domain.periodic, at, sys.grains);
      continue;
    }
    std::int64_t next = 0;
    for (auto id : sys.grains.id) next = std::max(next, id + 1);
    for (std::size_t i = 0; i < batch.positions.size(); ++i)
      sys.grains.add(next++, batch.positions[i], batch.diameters[i], batch.density, sp,
                     batch.velocities.empty() ? Vec3{} : batch.velocities[i]);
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

  std::vector<std::unique_ptr<Effect>> effects;
  for (const auto& cfg : scene.effects) {
    const EffectEntry* entry = registry.find(cfg.name);
    if (!entry) throw Error("effect '" + cfg.name + "' vanished from the registry");
    try {
      effects.push_back(entry->make(cfg.params, sys));
    } catch (const InputError& e) {
      // Effects name their key; the scene adds the file and the table.
      throw InputError(scene.file + ": [effects." + cfg.name + "] " + e.where(), e.problem(),
                       e.remedy());
    }
  }
  auto sim = std::make_unique<Simulation>(std::move(sys), std::move(effects));

  const StepLimit lim = sim->step_limit();
  const double dt = scene.run.dt;
  if (dt > lim.refuse)
    throw InputError(scene.file + ": [run] key 'dt'",
                     fmt::format("dt = {:g} s is above the stability bound {:g} s ({})", dt,
                                 lim.refuse, lim.reason),
                     fmt::format("choose dt <= {:.3g} s (recommended <= {:.3g} s)", lim.refuse,
                                 lim.warn));
  if (dt > lim.warn)
    warnings.push_back(fmt::format("[run] dt = {:g} s is above the recommended {:g} s ({}): "
                                   "results lose accuracy",
                                   dt, lim.warn, lim.reason));
  return sim;
}

}  // namespace bedshear
