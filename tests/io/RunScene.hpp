#pragma once
// A scene's text run with its output (snapshots, time series, XDMF, checkpoint) into a fresh
// folder under the temporary directory, for the output tests.
#include <filesystem>
#include <memory>
#include <string>

#include "effects/Registry.hpp"
#include "io/RunOutput.hpp"
#include "scene/Build.hpp"
#include "scene/Fingerprint.hpp"
#include "scene/SceneReader.hpp"

namespace bedshear::test {

struct FinishedRun {
  std::filesystem::path dir;
  std::unique_ptr<Simulation> sim;
};

inline FinishedRun run_scene(const std::string& text, const std::string& folder) {
  FinishedRun r{std::filesystem::temp_directory_path() / folder, nullptr};
  std::filesystem::remove_all(r.dir);
  std::vector<std::string> warnings;
  const auto reg = builtin_effects();
  Scene scene = parse_scene(text, "scene.toml", reg);
  scene.output.folder = r.dir.string();
  r.sim = build_simulation(scene, reg, warnings);
  RunOutput out(scene.output, scene_record(scene), *r.sim);
  r.sim->run(scene.run.end_time, 1000000, {&out});
  return r;
}

}  // namespace bedshear::test
