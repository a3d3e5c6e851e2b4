#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <limits>

#include "app/Commands.hpp"
#include "app/CostReport.hpp"
#include "app/SceneOptions.hpp"
#include "common/Error.hpp"
#include "common/MemoryBudget.hpp"
#include "effects/Registry.hpp"
#include "io/Checkpoint.hpp"
#include "io/OutputFolder.hpp"
#include "io/Progress.hpp"
#include "io/RunOutput.hpp"
#include "io/Trajectories.hpp"
#include "scene/Build.hpp"
#include "scene/CostModel.hpp"
#include "scene/Fingerprint.hpp"
#include "scene/SceneReader.hpp"

namespace bedshear::app {

namespace {

// Where the wall time went: the grain side (integrator, grain order, contacts, walls, gravity) and
// the liquid side (every fluid phase and the fluid forces on the grains), then each effect.
void print_cost(std::ostream& out, const CostProfile& c) {
  const double grains = c.grain_side(), liquid = c.liquid_side(), total = grains + liquid;
  if (!(total > 0)) return;
  out << fmt::format(
      "bedshear: cost: grains {:.3g} s ({:.0f} %), liquid and coupling {:.3g} s "
      "({:.0f} %, {:.0f} % of the grains' time); {} fluid steps, {} DEM steps; peak memory {}\n",
      grains, 100 * grains / total, liquid, 100 * liquid / total,
      grains > 0 ? 100 * liquid / grains : 0.0, c.fluid_steps, c.dem_steps,
      format_bytes(peak_resident_bytes()));
  std::string line =
      fmt::format("  integrator {:.3g} s, grain order {:.3g} s", c.integrator, c.reorder);
  for (const auto& e : c.effects)
    line += fmt::format(", {} {:.3g} s", e.effect, e.fluid_phases() + e.grain_forces);
  out << line << "\n";
}

void apply_overrides(const RunArgs& args, Scene& scene) {
  if (!args.output.empty()) scene.output.folder = args.output;
  apply_end_time(scene, args.end_time);
  if (args.overwrite && !args.restart.empty())
    throw InputError("--overwrite", "cannot be combined with --restart",
                     "--restart continues the run in its folder; --overwrite starts a new one");
}

}  // namespace

int run(const RunArgs& args) {
  const EffectRegistry registry = builtin_effects();
  Scene scene = read_scene(args.scene, registry);
  apply_overrides(args, scene);

  std::vector<std::string> warnings;
  auto sim = build_simulation(scene, registry, warnings);
  for (const auto& w : warnings) std::cerr << "bedshear: warning: " << w << "\n";
  // Grains are chosen in the scene's initial state, also when restarting.
  std::unique_ptr<TrajectoryOutput> trajectories;
  if (scene.output.trajectories.on)
    trajectories = std::make_unique<TrajectoryOutput>(
        scene.output.trajectories, scene.output.folder, scene.output.snapshot_interval,
        sim->system(), scene.file + ": [trajectories]");
  const SceneRecord record = scene_record(scene);
  if (!args.restart.empty()) {
    read_checkpoint(args.restart, record, *sim);
    const double t = sim->system().clock.time;
    if (t > scene.run.end_time + 0.5 * scene.run.dt)
      throw InputError("--restart",
                       fmt::format("the checkpoint is at t = {:g} s, past end_time = {:g} s", t,
                                   scene.run.end_time),
                       "raise [run] end_time, or give --end-time");
  }
  try {  // effects' setup errors (e.g. a box too small for the grains) before any file
    if (args.restart.empty())
      sim->initialise();
    else
      sim->resume();
  } catch (const InputError& e) {
    throw InputError(scene.file + ": " + e.where(), e.problem(), e.remedy());
  }
  // Only now, with the scene valid, is anything written.
  const OutputFolder folder(scene.output.folder, scene.file + ": [output] key 'folder'",
                            !args.restart.empty() ? FolderUse::restart
                            : args.overwrite      ? FolderUse::overwrite
                                                  : FolderUse::fresh);
  const System& sys = sim->system();
  std::cerr << fmt::format(
      "bedshear: {} grains, {} effects, dt = {:g} s, fluid step = {:g} s, "
      "from t = {:g} s to {:g} s -> {}\n",
      sys.grains.size(), sim->effects().size(), sys.clock.dt, sys.clock.fluid_dt(), sys.clock.time,
      scene.run.end_time, scene.output.folder);
  // Before the first step: what the cost model expects of the rest of the run.
  std::cerr << "bedshear: cost model: "
            << cost_summary(estimate_cost(run_size(scene, sys.grains.size(), sys.clock.time)))
            << "\n";

  RunOutput output(scene.output, record, *sim);
  Progress progress(std::cerr, isatty(fileno(stderr)) != 0, scene.run.end_time,
                    scene.output.progress_interval);
  std::vector<Observer*> observers{&output};
  if (trajectories) observers.push_back(trajectories.get());
  if (!args.quiet) observers.push_back(&progress);
  const long long max_steps =
      scene.run.max_steps > 0 ? scene.run.max_steps : std::numeric_limits<long long>::max();
  sim->set_profiling(true);
  sim->run(scene.run.end_time, max_steps, observers);
  if (!args.quiet) print_cost(std::cerr, sim->cost());
  return 0;
}

}  // namespace bedshear::app
