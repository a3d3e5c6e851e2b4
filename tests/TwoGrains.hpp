#pragma once
// The smallest scene that exercises the whole DEM: two 3 mm glass grains resting one on the
// other on the floor of a 10 x 10 x 20 mm box (periodic in x), with gravity, contacts and walls.
#include <memory>
#include <string>
#include <vector>

#include "effects/Registry.hpp"
#include "scene/Build.hpp"
#include "scene/SceneReader.hpp"

namespace bedshear::test {

inline const std::string kTwoGrains = R"(
[domain]
size = [0.01, 0.01, 0.02]
[[materials]]
name = "glass"
[[grains]]
species = "s"
material = "glass"
positions = [[0.005, 0.005, 0.0015], [0.005, 0.005, 0.0045]]
diameters = [3e-3]
[effects.gravity]
[effects.contacts]
[effects.walls]
[run]
dt = 1e-6
coupling_interval = 10
end_time = 2e-4
)";

inline std::unique_ptr<Simulation> build_scene(const std::string& text) {
  const auto reg = builtin_effects();
  std::vector<std::string> warnings;
  return build_simulation(parse_scene(text, "scene.toml", reg), reg, warnings);
}

}  // namespace bedshear::test
