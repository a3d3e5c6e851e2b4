// Restart continues bit-for-bit: 2N steps in one go equal N steps, a checkpoint, a fresh
// Simulation from the same scene restored from it, and N more steps.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "common/Error.hpp"
#include "effects/Registry.hpp"
#include "io/Checkpoint.hpp"
#include "scene/Build.hpp"
#include "scene/SceneReader.hpp"

using namespace bedshear;

namespace {

// A small periodic bed: generated grains falling onto the floor, touching, sliding, wrapping.
const std::string kScene = R"(
[domain]
size = [0.012, 0.012, 0.03]
periodic_x = true
periodic_y = true
lid_velocity = [[0.0, 0.05]]

[[materials]]
name = "glass"

[[grains]]
species = "small"
material = "glass"
count = 40
diameter = 2e-3
diameter_std = 1e-4
diameter_cut = 2e-4
region_lo = [0.0, 0.0, 0.001]
region_hi = [0.012, 0.012, 0.007]
seed = 7

[effects.gravity]
[effects.contacts]
[effects.walls]
[probes.wall_force]
[probes.momentum]

[run]
dt = 2e-6
coupling_interval = 10
end_time = 1.0
)";

std::unique_ptr<Simulation> build() {
  std::vector<std::string> warnings;
  const auto reg = builtin_effects();
  return build_simulation(parse_scene(kScene, "scene.toml", reg), reg, warnings);
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

}  // namespace

TEST(Checkpoint, RestartContinuesBitForBit) {
  const int n = 1000;  // fluid steps of 10 DEM steps of 2 us: the grains land and pile up within 2n
  auto straight = build();
  for (int i = 0; i < 2 * n; ++i) straight->step();

  const auto path = (std::filesystem::temp_directory_path() / "bedshear_test_checkpoint.h5").string();
  {
    auto first = build();
    for (int i = 0; i < n; ++i) first->step();
    write_checkpoint(path, *first, kScene);
  }
  auto resumed = build();
  read_checkpoint(path, *resumed);
  resumed->resume();
  for (int i = 0; i < n; ++i) resumed->step();
  std::filesystem::remove(path);

  const GrainSet& a = straight->system().grains;
  const GrainSet& b = resumed->system().grains;
  ASSERT_EQ(a.size(), 40u);
  EXPECT_EQ(straight->system().clock.step, resumed->system().clock.step);
  EXPECT_TRUE(same_bits(a.position, b.position));
  EXPECT_TRUE(same_bits(a.velocity, b.velocity));
  EXPECT_TRUE(same_bits(a.omega, b.omega));
  EXPECT_TRUE(same_bits(a.force, b.force));
  // The run must actually have contacts for the test to mean something; the probes' state
  // (the walls' impulses) continues too.
  std::map<std::string, double> probe, again;
  for (const auto& e : straight->effects()) e->probe(straight->system(), probe);
  for (const auto& e : resumed->effects()) e->probe(resumed->system(), again);
  EXPECT_GT(probe["contacts/count"], 10);
  EXPECT_LT(probe["wall_force/floor/impulse_z"], 0.0);
  EXPECT_EQ(probe, again);
}

TEST(Checkpoint, SameSceneGivesTheSameBits) {
  auto a = build();
  auto b = build();
  for (int i = 0; i < 200; ++i) {
    a->step();
    b->step();
  }
  EXPECT_TRUE(same_bits(a->system().grains.position, b->system().grains.position));
  EXPECT_TRUE(same_bits(a->system().grains.velocity, b->system().grains.velocity));
}

TEST(Checkpoint, MismatchedSceneIsRefused) {
  auto a = build();
  const auto path = (std::filesystem::temp_directory_path() / "bedshear_test_mismatch.h5").string();
  write_checkpoint(path, *a, kScene);
  std::string other = kScene;
  other.replace(other.find("count = 40"), 10, "count = 50");
  std::vector<std::string> warnings;
  const auto reg = builtin_effects();
  auto b = build_simulation(parse_scene(other, "other.toml", reg), reg, warnings);
  EXPECT_THROW(read_checkpoint(path, *b), IoError);
  std::filesystem::remove(path);
}
