// Snapshots, time series and the XDMF sidecar round-trip what the run had.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/Snapshot.hpp"
#include "tests/io/RunScene.hpp"

using namespace bedshear;
namespace fs = std::filesystem;

namespace {
const std::string kScene = R"(
[domain]
size = [0.01, 0.01, 0.02]
[[materials]]
name = "glass"
[[grains]]
species = "large"
material = "glass"
positions = [[0.005, 0.005, 0.0015], [0.005, 0.005, 0.00459]]
diameters = [3e-3]
[[grains]]
species = "small"
material = "glass"
positions = [[0.002, 0.002, 0.01]]
diameters = [2e-3]
[effects.gravity]
[effects.contacts]
[effects.walls]
[run]
dt = 1e-6
coupling_interval = 10
end_time = 2e-3
[output]
snapshot_interval = 5e-4
)";
}  // namespace

TEST(Output, SnapshotsRoundTripTheGrains) {
  const test::FinishedRun r = test::run_scene(kScene, "bedshear_test_output");
  const fs::path& dir = r.dir;
  const auto& sim = r.sim;

  const auto files = list_snapshots(dir.string());
  ASSERT_EQ(files.size(), 5u);  // t = 0, 0.5, 1, 1.5, 2 ms
  const Snapshot last = read_snapshot(files.back());
  const GrainSet& g = sim->system().grains;
  EXPECT_DOUBLE_EQ(last.time, sim->system().clock.time);
  ASSERT_EQ(last.grains.position.size(), g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_EQ(last.grains.position[i], g.position[i]);  // bit-exact
    EXPECT_EQ(last.grains.velocity[i], g.velocity[i]);
    EXPECT_EQ(last.grains.radius[i], g.radius[i]);
    EXPECT_EQ(last.grains.species[i], g.species[i]);
  }
  EXPECT_EQ(last.species_names, (std::vector<std::string>{"large", "small"}));
  // The lower large grain rests on the floor and carries the upper one: contacts are stored.
  EXPECT_GE(last.contacts.i.size(), 1u);
  EXPECT_EQ(last.contacts.i.size(), last.contacts.force_normal.size());

  std::ifstream x(dir / "run.xmf");
  std::stringstream ss;
  ss << x.rdbuf();
  const std::string xmf = ss.str();
  std::size_t grids = 0;
  for (std::size_t p = 0; (p = xmf.find("GridType=\"Uniform\"", p)) != std::string::npos; ++p)
    ++grids;
  EXPECT_EQ(grids, 5u);
  EXPECT_NE(xmf.find("snapshots/000004.h5:/grains/position"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "timeseries.h5"));
  EXPECT_TRUE(fs::exists(dir / "checkpoint.h5"));
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();
  fs::remove_all(dir);
}
