// Restart continues bit-for-bit: 2N fluid steps in one go equal N steps, an HDF5 checkpoint, a
// fresh Simulation from the same scene restored from it and N more steps: grains, liquid and
// every effect's saved state, to the bit. It is checked for the DEM scene below and, with the
// liquid added, for each effect of the registry (with the effects it needs) and for all of them
// together: an effect added to the registry is tested without a line more, and one that forgets
// part of its state in save() fails.
#include <gtest/gtest.h>

#include <algorithm>

#include <unistd.h>
#include <filesystem>

#include <map>
#include <set>
#include <string>

#include "common/Error.hpp"
#include "effects/Registry.hpp"
#include "io/Checkpoint.hpp"
#include "io/Hdf5.hpp"
#include "scene/Build.hpp"
#include "scene/Fingerprint.hpp"
#include "scene/SceneReader.hpp"
#include "tests/Messages.hpp"
#include "tests/SameBits.hpp"
#include "tests/io/H5Edit.hpp"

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

std::unique_ptr<Simulation> build(const std::string& text = kScene) {
  std::vector<std::string> warnings;
  const auto reg = builtin_effects();
  return build_simulation(parse_scene(text, "scene.toml", reg), reg, warnings);
}

SceneRecord record(const std::string& text) {
  return scene_record(parse_scene(text, "scene.toml", builtin_effects()));
}

using test::same_bits;

// kScene with `wanted` and, transitively, the effects they need, on a coarse grid.
std::string scene_with(const std::set<std::string>& wanted, const EffectRegistry& reg) {
  std::set<std::string> all = wanted;
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& name : std::set<std::string>(all))
      for (const auto& req : reg.find(name)->schema.requires_effects)
        grew |= all.insert(req).second;
  }
  std::string tables;
  for (const auto& name : all) {
    if (kScene.find("." + name + "]") != std::string::npos) continue;  // in kScene already
    tables += std::string(reg.find(name)->probe ? "[probes." : "[effects.") + name + "]\n" +
              (name == "fluid"            ? "cells = [4, 4, 8]\n"
               : name == "flow_rate"      ? "x = [0.006]\n"
               : name == "fluid_velocity" ? "points = [[0.006, 0.006, 0.01]]\n"
                                          : "");
  }
  std::string text = kScene;
  return text.insert(text.find("[run]"), tables);
}

class Recorder final : public StateWriter {
 public:
  std::map<std::string, std::pair<std::vector<double>, std::vector<std::int64_t>>> all;
  std::string prefix;
  void put(const std::string& n, const std::vector<double>& d) override {
    all[prefix + n].first = d;
  }
  void put(const std::string& n, const std::vector<std::int64_t>& d) override {
    all[prefix + n].second = d;
  }
};

// Every effect's saved state, as save() gives it, for comparing two runs.
std::map<std::string, std::pair<std::vector<double>, std::vector<std::int64_t>>> saved(
    const Simulation& sim) {
  Recorder r;
  for (const auto& e : sim.effects()) {
    r.prefix = std::string(e->name()) + "/";
    e->save(r);
  }
  return r.all;
}

// Runs the comparison; returns the straight run (and the resumed one) for further checks.
// `keep_all`: every step keeps the contacts' forces; else only the steps before the checkpoint
// and the end do, as a run's do (Simulation::step).
std::unique_ptr<Simulation> expect_restart_bit_for_bit(
    const std::string& text, int n, std::unique_ptr<Simulation>* resumed_out = nullptr,
    bool keep_all = true) {
  auto straight = build(text);
  for (int i = 0; i < 2 * n; ++i) straight->step(keep_all || i + 1 == 2 * n);

  const auto path = (std::filesystem::temp_directory_path() /
                     ("bedshear_test_every_effect_" + std::to_string(::getpid()) + ".h5"))
                        .string();
  {
    auto first = build(text);
    for (int i = 0; i < n; ++i) first->step(keep_all || i + 1 == n);
    write_checkpoint(path, *first, record(text));
  }
  auto resumed = build(text);
  read_checkpoint(path, record(text), *resumed);
  resumed->resume();
  for (int i = 0; i < n; ++i) resumed->step(keep_all || i + 1 == n);
  std::filesystem::remove(path);

  const System& a = straight->system();
  const System& b = resumed->system();
  EXPECT_EQ(a.clock.step, b.clock.step);
  EXPECT_TRUE(same_bits(a.grains.position, b.grains.position));
  EXPECT_TRUE(same_bits(a.grains.velocity, b.grains.velocity));
  EXPECT_TRUE(same_bits(a.grains.omega, b.grains.omega));
  EXPECT_TRUE(same_bits(a.grains.force, b.grains.force));
  EXPECT_EQ(a.fluid == nullptr, b.fluid == nullptr);
  if (a.fluid && b.fluid) {
    EXPECT_TRUE(same_bits(a.fluid->u, b.fluid->u));
    EXPECT_TRUE(same_bits(a.fluid->alpha, b.fluid->alpha));
  }
  const auto sa = saved(*straight), sb = saved(*resumed);
  for (const auto& [name, value] : sa) {
    const auto other = sb.find(name);
    EXPECT_TRUE(other != sb.end()) << name;
    if (other == sb.end()) continue;
    EXPECT_TRUE(same_bits(value.first, other->second.first)) << name;
    EXPECT_TRUE(same_bits(value.second, other->second.second)) << name;
  }
  // The grains must have moved for the comparison to mean something.
  double max_speed = 0;
  for (const auto& v : a.grains.velocity) max_speed = std::max(max_speed, norm(v));
  EXPECT_GT(max_speed, 1e-3);
  if (resumed_out) *resumed_out = std::move(resumed);
  return straight;
}

}  // namespace

TEST(Checkpoint, RestartContinuesBitForBit) {
  // 1000 fluid steps of 10 DEM steps of 2 us: the grains land and pile up within 2n.
  std::unique_ptr<Simulation> resumed;
  const auto straight = expect_restart_bit_for_bit(kScene, 1000, &resumed);
  ASSERT_EQ(straight->system().grains.size(), 40u);
  // The run must actually have contacts for the test to mean something; the probes' state
  // (the walls' impulses) continues too.
  std::map<std::string, double> probe, again;
  for (const auto& e : straight->effects()) e->probe(straight->system(), probe);
  for (const auto& e : resumed->effects()) e->probe(resumed->system(), again);
  EXPECT_GT(probe["contacts/count"], 10);
  EXPECT_LT(probe["wall_force/floor/impulse_z"], 0.0);
  EXPECT_EQ(probe, again);
}

TEST(Checkpoint, RestartContinuesBitForBitWithEachEffect) {
  const auto reg = builtin_effects();
  ASSERT_GE(reg.names().size(), 9u);
  for (const auto& name : reg.names()) {
    SCOPED_TRACE("effect " + name);
    expect_restart_bit_for_bit(scene_with({name}, reg), 150);
  }
}

TEST(Checkpoint, RestartContinuesBitForBitWhenOnlyTheReadStepsKeepTheContactForces) {
  // As a run steps: the contacts' forces written only before the checkpoint and at the end.
  expect_restart_bit_for_bit(kScene, 1000, nullptr, false);
  const auto reg = builtin_effects();
  for (const auto& name : reg.names()) {
    SCOPED_TRACE("effect " + name);
    expect_restart_bit_for_bit(scene_with({name}, reg), 150, nullptr, false);
  }
}

TEST(Checkpoint, RestartContinuesBitForBitWithAllEffects) {
  const auto reg = builtin_effects();
  const auto names = reg.names();
  expect_restart_bit_for_bit(scene_with({names.begin(), names.end()}, reg), 150);
}

TEST(Checkpoint, RestartContinuesBitForBitInTheShearedScenesSetUp) {
  // As a sheared bed under the liquid: every coupling effect, the Gaussian kernel, and a lid that
  // starts during the run (here at 4 ms, after the restart at 3 ms).
  const auto reg = builtin_effects();
  const auto names = reg.names();
  std::string text = scene_with({names.begin(), names.end()}, reg);
  text.replace(text.find("[effects.void_fraction]"), 23,
               "[effects.void_fraction]\nkernel = \"gaussian\"");
  text.replace(text.find("lid_velocity = [[0.0, 0.05]]"), 28,
               "lid_velocity = [[0.0, 0.0], [0.004, 0.106]]");
  expect_restart_bit_for_bit(text, 150);
}

TEST(Checkpoint, RestartContinuesBitForBitWithTheSelfInducedCorrection) {
  // Every effect with the drag's self-induced velocity correction on: its per-grain history
  // continues to the bit, with each kernel.
  const auto reg = builtin_effects();
  const auto names = reg.names();
  for (const std::string kernel : {"divided", "gaussian", "centre"}) {
    SCOPED_TRACE("kernel " + kernel);
    std::string text = scene_with({names.begin(), names.end()}, reg);
    text.replace(text.find("[effects.void_fraction]"), 23,
                 "[effects.void_fraction]\nkernel = \"" + kernel + "\"");
    text.replace(text.find("[effects.drag]"), 14,
                 "[effects.drag]\nself_induced = \"balachandar2019\"");
    expect_restart_bit_for_bit(text, 150);
  }
}

TEST(Checkpoint, RestartContinuesBitForBitWithHeldAndPrescribedGrains) {
  // Every effect, plus a held grain above the bed and one prescribed to drift through the liquid.
  const auto reg = builtin_effects();
  const auto names = reg.names();
  std::string text = scene_with({names.begin(), names.end()}, reg);
  const std::string extra = R"(
[[grains]]
species = "held"
material = "glass"
positions = [[0.003, 0.003, 0.012]]
diameters = [3e-3]
fixed = true

[[grains]]
species = "prescribed"
material = "glass"
positions = [[0.006, 0.006, 0.02]]
diameters = [3e-3]
velocities = [[0.01, 0.0, 0.0]]
prescribed = true
)";
  text.insert(text.find("[effects.gravity]"), extra);
  const auto sim = expect_restart_bit_for_bit(text, 150);
  const GrainSet& g = sim->system().grains;
  EXPECT_EQ(std::count(g.fixed.begin(), g.fixed.end(), GrainSet::kHeld), 1);
  EXPECT_EQ(std::count(g.fixed.begin(), g.fixed.end(), GrainSet::kPrescribed), 1);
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
  write_checkpoint(path, *a, record(kScene));
  std::string other = kScene;
  other.replace(other.find("count = 40"), 10, "count = 50");
  std::vector<std::string> warnings;
  const auto reg = builtin_effects();
  auto b = build_simulation(parse_scene(other, "other.toml", reg), reg, warnings);
  EXPECT_THROW(read_checkpoint(path, record(other), *b), InputError);
  std::filesystem::remove(path);
}

TEST(Checkpoint, LosingOrShorteningAnyDatasetIsRefused) {
  // Every effect's state, the grains, the liquid and the lists: each effect reads some of its
  // datasets only when present (checkpoints of older versions), so without the manifest a lost
  // one would restart silently, and not bit-for-bit.
  const auto reg = builtin_effects();
  const auto names = reg.names();
  const std::string text = scene_with({names.begin(), names.end()}, reg);
  const auto good = (std::filesystem::temp_directory_path() /
                     ("bedshear_test_manifest_" + std::to_string(::getpid()) + ".h5"))
                        .string();
  const std::string bad = good + ".bad";
  {
    auto sim = build(text);
    for (int i = 0; i < 30; ++i) sim->step(true);
    write_checkpoint(good, *sim, record(text));
  }
  const auto datasets = h5::File::open(good).datasets();
  ASSERT_GT(datasets.size(), 60u);
  auto refusal = [&](const std::string& file) {
    auto sim = build(text);
    return test::message_of([&] { read_checkpoint(file, record(text), *sim); });
  };
  ASSERT_EQ(refusal(good), "");
  for (const auto& [name, n] : datasets) {
    if (name == "manifest") continue;  // without one, the file is read as an older version's
    SCOPED_TRACE(name);
    std::filesystem::copy_file(good, bad, std::filesystem::copy_options::overwrite_existing);
    test::drop_dataset(bad, name);
    // Named in full, or as the effect names its own state (effects/drag/ + drag/k).
    const std::string dropped = refusal(bad);
    const std::size_t own = name.starts_with("effects/") ? name.find('/', 8) + 1 : 0;
    EXPECT_TRUE(dropped.find(name.substr(own)) != std::string::npos) << dropped;
    if (n == 0) continue;
    // One value fewer, as doubles in one dimension: refused by the reader, the effect's own check
    // or the manifest, whichever sees it first.
    std::filesystem::copy_file(good, bad, std::filesystem::copy_options::overwrite_existing);
    test::replace_dataset(bad, name, {n - 1}, 0.0);
    EXPECT_NE(refusal(bad), "");
  }
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}
