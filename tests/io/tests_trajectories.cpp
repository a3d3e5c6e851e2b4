// Trajectories of chosen grains in one file: a Hertz impact on the floor recorded at every step
// against Hertz's contact time, and a restarted run continuing the file bit-for-bit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "common/Error.hpp"
#include "effects/Registry.hpp"
#include "io/Checkpoint.hpp"
#include "io/Hdf5.hpp"
#include "io/RunOutput.hpp"
#include "io/Snapshot.hpp"
#include "io/Trajectories.hpp"
#include "scene/Build.hpp"
#include "scene/Fingerprint.hpp"
#include "scene/SceneReader.hpp"
#include "tests/SameBits.hpp"

using namespace bedshear;
namespace fs = std::filesystem;

namespace {

// A 2 mm glass grain 0.01 mm above the floor at 0.5 m/s, nearly elastic (e = 0.99), and a
// second grain that is not recorded.
const std::string kImpact = R"(
[domain]
size = [0.01, 0.01, 0.01]
lid = false
[[materials]]
name = "glass"
restitution = 0.99
[[grains]]
species = "s"
material = "glass"
positions = [[0.005, 0.005, 0.00101], [0.002, 0.002, 0.005]]
diameters = [2e-3]
velocities = [[0.0, 0.0, -0.5], [0.0, 0.0, 0.0]]
[effects.gravity]
[effects.walls]
[run]
dt = 1e-7
end_time = 1.2e-4
[trajectories]
ids = [0]
)";

struct Output {
  std::unique_ptr<RunOutput> run;
  std::unique_ptr<TrajectoryOutput> trajectories;
  std::vector<Observer*> observers() { return {run.get(), trajectories.get()}; }
};

Output outputs(const Scene& scene, const Simulation& sim) {
  return {std::make_unique<RunOutput>(scene.output, scene_record(scene), sim),
          std::make_unique<TrajectoryOutput>(scene.output.trajectories, scene.output.folder,
                                             scene.output.snapshot_interval, sim.system(),
                                             "[trajectories]")};
}

Scene scene_in(const std::string& text, const fs::path& dir) {
  Scene s = parse_scene(text, "scene.toml", builtin_effects());
  s.output.folder = dir.string();
  return s;
}

std::unique_ptr<Simulation> build(const Scene& s) {
  std::vector<std::string> warnings;
  return build_simulation(s, builtin_effects(), warnings);
}

}  // namespace

// Hertz (e.g. Johnson, Contact Mechanics, 1985, section 11.4): a sphere of mass m and radius R
// hitting a half-space at speed v stays in contact t_c = 2.868 (m^2 / (R E*^2 v))^(1/5), with
// E* = E / (2 (1 - nu^2)) for a wall of the grain's material. Every DEM step is a row; the
// contact time is the span of rows whose force exceeds the weight, to 1 % (the damping of
// e = 0.99 and the step count's resolution are both below 0.5 %).
TEST(Trajectories, HertzImpactRecordedAtEveryStepInOneFile) {
  const fs::path dir = fs::temp_directory_path() / "bedshear_test_trajectories";
  fs::remove_all(dir);
  const Scene scene = scene_in(kImpact, dir);
  auto sim = build(scene);
  Output out = outputs(scene, *sim);
  sim->run(scene.run.end_time, 1000000000, out.observers());
  ASSERT_EQ(list_snapshots(dir.string()).size(), 2u);  // first and last only

  const h5::File f = h5::File::open((dir / "trajectories.h5").string());
  EXPECT_EQ(f.read_int("trajectories/id"), (std::vector<std::int64_t>{0}));
  const auto time = f.read_real("trajectories/time");
  const auto force = f.read_real("trajectories/force");
  const auto position = f.read_real("trajectories/position");
  ASSERT_EQ(time.size(), 1201u);  // every step and the initial state
  ASSERT_EQ(force.size(), 3 * time.size());
  EXPECT_EQ(position[3 * 1200 + 2], sim->system().grains.position[0].z);

  const double m = 2500 * std::numbers::pi / 6 * 8e-9, R = 1e-3, v = 0.5;
  const double E = 0.46e9, nu = 0.245;
  const double Es = E / (2 * (1 - nu * nu));
  const double tc = 2.868 * std::pow(m * m / (R * Es * Es * v), 0.2);
  double first = -1, last = -1;
  for (std::size_t r = 0; r < time.size(); ++r)
    if (force[3 * r + 2] > 0) {
      if (first < 0) first = time[r];
      last = time[r];
    }
  ASSERT_GT(first, 0.0);
  EXPECT_NEAR(last - first, tc, 0.01 * tc);
  fs::remove_all(dir);
}

// 2N fluid steps in one run, against N steps, a checkpoint and N more from it: the trajectory
// file is the same, bit for bit, sampled every 3 fluid steps.
TEST(Trajectories, RestartContinuesTheFileBitForBit) {
  std::string text = kImpact;
  text.replace(text.find("ids = [0]"), 9,
               "ids = [1]\nregion_lo = [0.004, 0.004, 0.0]\n"
               "region_hi = [0.006, 0.006, 0.002]\nevery = 3");
  text.replace(text.find("dt = 1e-7"), 9, "dt = 1e-7\ncoupling_interval = 5");
  const fs::path one = fs::temp_directory_path() / "bedshear_test_traj_one";
  const fs::path two = fs::temp_directory_path() / "bedshear_test_traj_two";
  fs::remove_all(one);
  fs::remove_all(two);
  {
    const Scene scene = scene_in(text, one);
    auto sim = build(scene);
    Output out = outputs(scene, *sim);
    sim->run(1.2e-4, 1000000000, out.observers());
  }
  {
    const Scene scene = scene_in(text, two);
    auto sim = build(scene);
    Output out = outputs(scene, *sim);
    sim->run(0.6e-4, 1000000000, out.observers());
  }
  {
    const Scene scene = scene_in(text, two);
    auto sim = build(scene);
    Output out = outputs(scene, *sim);
    read_checkpoint((two / "checkpoint.h5").string(), scene_record(scene), *sim);
    sim->resume();
    sim->run(1.2e-4, 1000000000, out.observers());
  }
  const h5::File a = h5::File::open((one / "trajectories.h5").string());
  const h5::File b = h5::File::open((two / "trajectories.h5").string());
  EXPECT_EQ(a.read_int("trajectories/id"), (std::vector<std::int64_t>{1, 0}));
  EXPECT_EQ(b.read_int("trajectories/id"), a.read_int("trajectories/id"));
  // Every 3 fluid steps of 5 DEM steps over 240 fluid steps: rows 0, 3, ..., 240.
  EXPECT_EQ(a.read_real("trajectories/time").size(), 81u);
  for (const char* set : {"time", "step", "position", "velocity", "omega", "force"}) {
    const auto x = a.read_real(std::string("trajectories/") + set);
    const auto y = b.read_real(std::string("trajectories/") + set);
    ASSERT_EQ(x.size(), y.size()) << set;
    EXPECT_TRUE(test::same_bits(x, y)) << set;
  }
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST(Trajectories, BadChoicesAreRefusedNamingTheKey) {
  auto refusal = [](const std::string& table) {
    std::string text = kImpact;
    text.replace(text.find("ids = [0]"), 9, table);
    try {
      const Scene scene = scene_in(text, fs::temp_directory_path() / "bedshear_test_traj_bad");
      auto sim = build(scene);
      TrajectoryOutput out(scene.output.trajectories, scene.output.folder, 0, sim->system(),
                           "[trajectories]");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal("ids = [5]").find("key 'ids'"), std::string::npos);
  EXPECT_NE(refusal("ids = [0.5]").find("key 'ids'"), std::string::npos);
  // Beyond what an integer holds: refused, not cast (undefined behaviour).
  EXPECT_NE(refusal("ids = [1e300]").find("1e+300 is not a grain id"), std::string::npos);
  EXPECT_NE(refusal("every = 2").find("no grains chosen"), std::string::npos);
  EXPECT_NE(refusal("region_lo = [0, 0, 0.009]\nregion_hi = [0.01, 0.01, 0.01]").find("region"),
            std::string::npos);
}
