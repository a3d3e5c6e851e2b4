// Grains taken from an earlier run's snapshot arrive exactly as stored; grains above the new
// box are left out.
#include <gtest/gtest.h>

#include <filesystem>

#include "effects/Registry.hpp"
#include "io/RunOutput.hpp"
#include "io/Snapshot.hpp"
#include "scene/Build.hpp"
#include "scene/Fingerprint.hpp"
#include "scene/SceneReader.hpp"

using namespace bedshear;
namespace fs = std::filesystem;

TEST(FromSnapshot, GrainsArriveAsStoredAndThoseAboveTheLidAreLeftOut) {
  const fs::path dir = fs::temp_directory_path() / "bedshear_test_from_snapshot";
  fs::remove_all(dir);
  const auto reg = builtin_effects();
  std::vector<std::string> warnings;
  const std::string tall = R"(
[domain]
size = [0.01, 0.01, 0.04]
[[materials]]
name = "glass"
[[grains]]
species = "a"
material = "glass"
positions = [[0.005, 0.005, 0.005], [0.005, 0.005, 0.015], [0.005, 0.005, 0.035]]
diameters = [2e-3]
velocities = [[0.01, 0.0, 0.0], [0.0, 0.02, 0.0], [0.0, 0.0, -0.03]]
[effects.gravity]
[run]
dt = 1e-5
end_time = 1e-3
)";
  Scene first = parse_scene(tall, "tall.toml", reg);
  first.output.folder = dir.string();
  auto sim = build_simulation(first, reg, warnings);
  RunOutput out(first.output, scene_record(first), *sim);
  sim->run(first.run.end_time, 1000000, {&out});
  const auto files = list_snapshots(dir.string());
  ASSERT_FALSE(files.empty());

  const std::string low = R"(
[domain]
size = [0.01, 0.01, 0.02]
[[materials]]
name = "glass"
[[grains]]
species = "a"
material = "glass"
from_snapshot = ")" + files.back() +
                          R"("
[effects.gravity]
[run]
dt = 1e-5
end_time = 1e-3
)";
  auto second = build_simulation(parse_scene(low, "low.toml", reg), reg, warnings);
  const GrainSet& a = sim->system().grains;
  const GrainSet& b = second->system().grains;
  ASSERT_EQ(b.size(), 2u);  // the grain at z = 35 mm is above the 20 mm lid
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(b.position[i], a.position[i]);
    EXPECT_EQ(b.velocity[i], a.velocity[i]);
    EXPECT_EQ(b.radius[i], a.radius[i]);
    EXPECT_EQ(b.mass[i], a.mass[i]);
  }
  fs::remove_all(dir);
}
