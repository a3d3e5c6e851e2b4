#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <limits>

#include "app/Commands.hpp"
#include "effects/Registry.hpp"
#include "io/Checkpoint.hpp"
#include "io/Progress.hpp"
#include "io/RunOutput.hpp"
#include "io/Trajectories.hpp"
#include "scene/Build.hpp"
#include "scene/SceneReader.hpp"

namespace bedshear::app {

int run(const RunArgs& args) {
  const EffectRegistry registry = builtin_effects();
  Scene scene = read_scene(args.scene, registry);
  if (!args.output.empty()) scene.output.folder = args.output;
  if (args.end_time > 0) scene.run.end_time = args.end_time;

  std::vector<std::string> warnings;
  auto sim = build_simulation(scene, registry, warnings);
  for (const auto& w : warnings) std::cerr << "bedshear: warning: " << w << "\n";
  // Grains are chosen in the scene's initial state, also when restarting.
  std::unique_ptr<TrajectoryOutput> trajectories;
  if (scene.output.trajectories.on)
    trajectories = std::make_unique<TrajectoryOutput>(
        scene.output.trajectories, scene.output.folder, scene.output.snapshot_interval,
        sim->system(), scene.file + ": [trajectories]");
  // Only now, with the scene valid, is anything written.
  prepare_output_folder(scene.output.folder, scene.file + ": [output] key 'folder'");
  if (!args.restart.empty()) {
    read_checkpoint(args.restart, *sim);
    sim->resume();
  }
  const System& sys = sim->system();
  std::cerr << fmt::format("bedshear: {} grains, {} effects, dt = {:g} s, fluid step = {:g} s, "
                           "from t = {:g} s to {:g} s -> {}\n",
                           sys.grains.size(), sim->effects().size(), sys.clock.dt,
                           sys.clock.fluid_dt(), sys.clock.time, scene.run.end_time,
                           scene.output.folder);

  RunOutput output(scene.output, scene.text, *sim);
  Progress progress(std::cerr, isatty(fileno(stderr)) != 0, scene.run.end_time,
                    scene.output.progress_interval);
  std::vector<Observer*> observers{&output};
  if (trajectories) observers.push_back(trajectories.get());
  if (!args.quiet) observers.push_back(&progress);
  const long long max_steps = scene.run.max_steps > 0 ? scene.run.max_steps
                                                      : std::numeric_limits<long long>::max();
  sim->run(scene.run.end_time, max_steps, observers);
  return 0;
}

}  // namespace bedshear::app
