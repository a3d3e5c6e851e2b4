// Snapshots, time series and the XDMF sidecar round-trip what the run had.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/Snapshot.hpp"
#include "tests/io/MemoryState.hpp"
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

TEST(Output, SnapshotsAndCheckpointsReadStepsThatKeptTheContactForces) {
  // Checkpoints every 0.7 ms, snapshots every 0.5 ms: the run asks the steps before each to keep
  // the contacts' forces (a snapshot of forces not kept is refused, so the run would stop), and
  // only those.
  std::string text = kScene;
  text += "checkpoint_interval = 7e-4\n";
  std::vector<std::string> warnings;
  const auto reg = builtin_effects();
  Scene scene = parse_scene(text, "scene.toml", reg);
  const fs::path dir = fs::temp_directory_path() / "bedshear_test_kept_forces";
  fs::remove_all(dir);
  scene.output.folder = dir.string();
  auto sim = build_simulation(scene, reg, warnings);
  struct Watch final : Observer {
    std::vector<std::pair<double, bool>> kept;  // (time, the contacts' forces were kept)
    void observe(const System& sys, const std::vector<std::unique_ptr<Effect>>& effects) override {
      test::MemoryState m;
      for (const auto& e : effects)
        if (e->name() == "walls") e->save(m);
      kept.emplace_back(sys.clock.time, m.get_int("walls/forces_kept").at(0) != 0);
    }
  } watch;
  RunOutput out(scene.output, scene_record(scene), *sim);
  sim->run(scene.run.end_time, 1000000, {&out, &watch});
  ASSERT_EQ(watch.kept.size(), 200u);  // 2 ms of fluid steps of 10 us
  int unkept = 0;
  for (const auto& [t, k] : watch.kept) {
    const double snap = t / 5e-4, check = t / 7e-4;
    const bool read = std::abs(snap - std::round(snap)) < 1e-6 ||
                      std::abs(check - std::round(check)) < 1e-6 || t > 2e-3 - 1e-8;
    EXPECT_EQ(k, read) << "t = " << t;
    unkept += k ? 0 : 1;
  }
  EXPECT_EQ(unkept, 200 - 4 - 2);  // snapshots at 0.5 ... 2 ms, checkpoints at 0.7 and 1.4 ms
  const Snapshot last = read_snapshot(list_snapshots(dir.string()).back());
  EXPECT_GE(last.contacts.i.size(), 1u);
  fs::remove_all(dir);
}
