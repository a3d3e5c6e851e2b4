// bedshear estimate: the cost model's wall time and peak memory of a scene's run, before it runs.
#include <fmt/format.h>

#include <iostream>

#include "app/Commands.hpp"
#include "app/CostReport.hpp"
#include "app/SceneOptions.hpp"
#include "common/Error.hpp"
#include "effects/Registry.hpp"
#include "scene/Build.hpp"
#include "scene/CostModel.hpp"
#include "scene/SceneReader.hpp"

namespace bedshear::app {

int estimate(const EstimateArgs& args) {
  const EffectRegistry registry = builtin_effects();
  Scene scene = read_scene(args.scene, registry);
  apply_end_time(scene, args.end_time);
  std::size_t grains = 0;
  if (args.grains) {
    if (*args.grains < 0)
      throw InputError("--grains", fmt::format("{} is negative", *args.grains),
                       "give the number of grains the run will have, e.g. --grains 10000");
    grains = static_cast<std::size_t>(*args.grains);
  } else {  // the scene's own grains: generated, or read from its from_snapshot files
    std::vector<std::string> warnings;
    try {
      grains = build_simulation(scene, registry, warnings)->system().grains.size();
    } catch (const InputError& e) {
      if (e.where().find("from_snapshot") == std::string::npos) throw;
      throw InputError(e.where(), e.problem(),
                       e.remedy() + "; or give --grains N, the grains that snapshot will hold");
    }
  }
  const CostEstimate e = estimate_cost(run_size(scene, grains, 0.0));
  if (args.json)
    std::cout << cost_json(args.scene, e) << "\n";
  else
    std::cout << fmt::format("{}: {}\n", args.scene, cost_summary(e));
  return 0;
}

}  // namespace bedshear::app
