// Grains kept in spatial order (Simulation::set_grain_order, dem/SpatialOrder.hpp): a new order
// of the same state changes no output keyed by id, by a bit; the physics after it is the same
// to round-off; ids stay where they are in every snapshot while the run re-sorts; and the order
// is kept across a checkpoint, so that a restart after a re-sort continues bit-for-bit.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "effects/Registry.hpp"
#include "io/Checkpoint.hpp"
#include "io/Hdf5.hpp"
#include "io/RunOutput.hpp"
#include "io/Snapshot.hpp"
#include "scene/Build.hpp"
#include "scene/Fingerprint.hpp"
#include "scene/SceneReader.hpp"
#include "tests/SameBits.hpp"
#include "tests/Shuffled.hpp"

using namespace bedshear;

namespace {

// Grains generated at random places fall through water (drag, void fraction) onto the floor
// of a box periodic along x and y, with contacts and walls: 60 grains in 24 mm x 12 mm.
const std::string kScene = R"(
[domain]
size = [0.024, 0.012, 0.03]
periodic_x = true
periodic_y = true
lid_velocity = [[0.0, 0.05]]

[[materials]]
name = "glass"

[[grains]]
species = "small"
material = "glass"
count = 60
diameter = 2e-3
diameter_std = 1e-4
diameter_cut = 2e-4
region_lo = [0.0, 0.0, 0.001]
region_hi = [0.024, 0.012, 0.005]
seed = 7

[effects.gravity]
[effects.contacts]
[effects.walls]
[effects.fluid]
density = 1000.0
viscosity = 1e-3
cells = [6, 3, 8]
[effects.void_fraction]
[effects.drag]
[probes.wall_force]
[probes.momentum]

[run]
dt = 2e-6
coupling_interval = 10
end_time = 1.0
)";

// Fluid steps after which the grains have landed (40 ms: from 5 mm at most, g (1 - 1000/2500)).
constexpr int kLanded = 2000;

Scene scene(const std::string& folder = "out") {
  Scene s = parse_scene(kScene, "scene.toml", builtin_effects());
  s.output.folder = folder;
  return s;
}

std::unique_ptr<Simulation> build() {
  std::vector<std::string> warnings;
  return build_simulation(scene(), builtin_effects(), warnings);
}

// The same fall with every fluid force, whose pressure gradient, viscous force and virtual
// mass are held over a fluid step (Effect::hold_grain_forces), and 50 DEM steps per fluid step,
// so that re-sorts fall between fluid steps.
std::unique_ptr<Simulation> build_held() {
  std::string text = kScene;
  const auto insert = [&](const std::string& after, const std::string& what) {
    const std::size_t at = text.find(after);
    EXPECT_NE(at, std::string::npos) << after;
    text.replace(at, after.size(), after + what);
  };
  insert("[effects.drag]\n",
         "[effects.pressure_gradient]\n[effects.viscous_force]\n"
         "[effects.virtual_mass]\n");
  text.replace(text.find("coupling_interval = 10"), 22, "coupling_interval = 50");
  std::vector<std::string> warnings;
  return build_simulation(parse_scene(text, "scene.toml", builtin_effects()), builtin_effects(),
                          warnings);
}

std::filesystem::path temp(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("bedshear_grain_order_" + name + "_" + std::to_string(::getpid()));
}

using test::shuffled;

// Every dataset of an HDF5 file, numbers as doubles (ids and counts are exact in a double).
std::map<std::string, std::vector<double>> datasets(const std::string& path) {
  const h5::File f = h5::File::open(path);
  std::map<std::string, std::vector<double>> out;
  auto walk = [&](const std::string& group, auto&& self) -> void {
    for (const auto& child : f.children(group)) {
      const std::string name = group == "/" ? child : group + "/" + child;
      if (f.is_group(name))
        self(name, self);
      else if (name != "species")  // the species' names, strings
        out[name] = f.read_real(name);
    }
  };
  walk("/", walk);
  return out;
}

using test::same_bits;

// Writes the first snapshot and time-series row of `sim`'s current state into `dir`.
void write_now(const Simulation& sim, const std::filesystem::path& dir) {
  std::filesystem::remove_all(dir);
  OutputSettings o;
  o.folder = dir.string();
  o.snapshot_interval = sim.system().clock.fluid_dt();
  RunOutput out(o, scene_record(scene()), sim);
  out.start(sim.system(), sim.effects());
}

// Positions by grain id.
std::map<std::int64_t, Vec3> by_id(const GrainSet& g) {
  std::map<std::int64_t, Vec3> m;
  for (std::size_t i = 0; i < g.size(); ++i) m[g.id[i]] = g.position[i];
  return m;
}

}  // namespace

TEST(GrainOrder, APermutationChangesNoOutputKeyedById) {
  auto sim = build();
  for (int i = 0; i < kLanded; ++i) sim->step();  // contacts with grains and the floor
  std::map<std::string, double> probe;
  for (const auto& e : sim->effects()) e->probe(sim->system(), probe);
  ASSERT_GT(probe["contacts/count"], 10);  // about one layer: on the floor and side by side
  ASSERT_GT(probe["walls/count"], 5);
  ASSERT_GT(sim->reorders(), 0);  // the run has re-sorted already

  const auto a = temp("a"), b = temp("b");
  write_now(*sim, a);
  const Permutation p = shuffled(sim->system().grains.size(), 3);
  sim->reorder(p);
  write_now(*sim, b);
  const auto da = datasets((a / "snapshots" / "000000.h5").string());
  const auto db = datasets((b / "snapshots" / "000000.h5").string());
  ASSERT_EQ(da.size(), db.size());
  EXPECT_TRUE(da.count("contacts/i") && da.count("grains/force_drag") && da.count("fluid/alpha"));
  for (const auto& [name, v] : da) EXPECT_TRUE(same_bits(v, db.at(name))) << name;
  // Grains by id; each pair as (larger id, smaller), sorted, then the walls' rows by grain.
  const auto& id = da.at("grains/id");
  for (std::size_t k = 0; k < id.size(); ++k) EXPECT_EQ(id[k], static_cast<double>(k));
  const auto& ci = da.at("contacts/i");
  const auto& cj = da.at("contacts/j");
  std::size_t pairs = 0;
  while (pairs < ci.size() && cj[pairs] >= 0) ++pairs;
  EXPECT_GT(pairs, 10u);
  for (std::size_t k = 0; k < pairs; ++k) {
    EXPECT_GT(ci[k], cj[k]);
    if (k > 0) {
      EXPECT_TRUE(ci[k - 1] < ci[k] || (ci[k - 1] == ci[k] && cj[k - 1] < cj[k]));
    }
  }
  for (std::size_t k = pairs; k < ci.size(); ++k) {  // walls: by grain, then wall index
    EXPECT_LT(cj[k], 0.0);
    if (k > pairs) {
      EXPECT_TRUE(ci[k - 1] < ci[k] || (ci[k - 1] == ci[k] && cj[k - 1] > cj[k]));
    }
  }
  // The time series: probes are sums over grains, taken in the new order: equal to round-off.
  const auto ta = datasets((a / "timeseries.h5").string());
  const auto tb = datasets((b / "timeseries.h5").string());
  for (const auto& [name, v] : ta) {
    ASSERT_EQ(v.size(), tb.at(name).size()) << name;
    for (std::size_t k = 0; k < v.size(); ++k)
      EXPECT_NEAR(v[k], tb.at(name)[k], 1e-13 * std::max(1.0, std::fabs(v[k]))) << name;
  }
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

TEST(GrainOrder, RunsInAnotherOrderAgreeToRoundOff) {
  // The same state in two orders gives the same forces but for the order of their sums: the
  // runs differ by round-off only, which 500 DEM steps of a settling bed amplify little.
  auto one = build(), two = build();
  for (int i = 0; i < kLanded; ++i) {
    one->step();
    two->step();
  }
  two->reorder(shuffled(two->system().grains.size(), 9));
  for (int i = 0; i < 50; ++i) {
    one->step();
    two->step();
  }
  const auto x1 = by_id(one->system().grains), x2 = by_id(two->system().grains);
  double worst = 0;
  for (const auto& [id, x] : x1) worst = std::max(worst, norm(x - x2.at(id)));
  EXPECT_LT(worst, 1e-12);  // m, against grains of 2 mm: 5e-10 of a diameter
  EXPECT_GT(two->reorders(), one->reorders());
}

TEST(GrainOrder, ARunInSpatialOrderAgreesWithOneInTheGivenOrder) {
  // Sorted at the start, right after the first fluid phases (the kernel weights of the given
  // order must not be used for the sorted grains): the same falling grains as in the order they
  // were generated in, to round-off.
  auto sorted = build(), given = build();
  given->set_grain_order(false);
  for (int i = 0; i < 200; ++i) {
    sorted->step();
    given->step();
  }
  EXPECT_GE(sorted->reorders(), 1);
  EXPECT_EQ(given->reorders(), 0);
  const auto x1 = by_id(sorted->system().grains), x2 = by_id(given->system().grains);
  double worst = 0, moved = 0;
  for (const auto& [id, x] : x1) worst = std::max(worst, norm(x - x2.at(id)));
  for (const auto& v : given->system().grains.velocity) moved = std::max(moved, norm(v));
  EXPECT_GT(moved, 0.02);   // m/s: falling, g (1 - 1000/2500) 4 ms = 0.024 m/s
  EXPECT_LT(worst, 1e-12);  // m, against grains of 2 mm
}

TEST(GrainOrder, HeldForcesFollowEveryReSortBetweenFluidSteps) {
  // The held forces are a per-grain sum made at the fluid step (GrainSet::held_force); the
  // contacts ask for a new order whenever they rebuild their neighbour list, at any DEM step.
  auto sorted = build_held(), given = build_held();
  given->set_grain_order(false);
  long long within = 0;  // fluid steps with a re-sort among their DEM steps
  for (int n = 0; n < 200; ++n) {
    const long long before = sorted->reorders();
    sorted->step();
    given->step();
    if (n > 0 && sorted->reorders() > before) ++within;
  }
  ASSERT_GT(within, 0);
  EXPECT_EQ(given->reorders(), 0);
  // Not zero: the liquid's pressure carries the grains' buoyancy.
  double held = 0;
  for (const Vec3& f : sorted->system().grains.held_force) held = std::max(held, norm(f));
  EXPECT_GT(held, 1e-5);  // N: rho_f V g of a 2 mm grain is 4.1e-5 N
  const auto x1 = by_id(sorted->system().grains), x2 = by_id(given->system().grains);
  double worst = 0;
  for (const auto& [id, x] : x1) worst = std::max(worst, norm(x - x2.at(id)));
  // m, against grains of 2 mm, over 20 ms of their fall (9 re-sorts between fluid steps): the
  // two orders differ in the order of sums only (measured 1.4e-16 m). Held forces left in the
  // old order after a re-sort give grains other grains' buoyancy: 1.2e-2 m.
  EXPECT_LT(worst, 1e-12);
}

TEST(GrainOrder, IdsStayInPlaceInEverySnapshotWhileTheRunReSorts) {
  const auto dir = temp("run");
  std::filesystem::remove_all(dir);
  Scene s = scene(dir.string());
  s.output.snapshot_interval = 0.005;
  std::vector<std::string> warnings;
  auto sim = build_simulation(s, builtin_effects(), warnings);
  RunOutput out(s.output, scene_record(s), *sim);
  sim->run(0.03, 1000000, {&out});
  EXPECT_GT(sim->reorders(), 2);
  // Stored out of id order now, written in it.
  EXPECT_FALSE(std::is_sorted(sim->system().grains.id.begin(), sim->system().grains.id.end()));
  const auto files = list_snapshots(dir.string());
  ASSERT_GE(files.size(), 6u);
  for (const auto& file : files) {
    const h5::File f = h5::File::open(file);
    const auto id = f.read_int("grains/id");
    ASSERT_EQ(id.size(), 60u) << file;
    for (std::size_t k = 0; k < id.size(); ++k) EXPECT_EQ(id[k], static_cast<std::int64_t>(k));
  }
  // The last snapshot is the final state, grain by grain.
  const h5::File last = h5::File::open(files.back());
  const auto x = last.read_vec3("grains/position");
  const auto final_x = by_id(sim->system().grains);
  for (std::size_t k = 0; k < x.size(); ++k)
    EXPECT_EQ(x[k], final_x.at(static_cast<std::int64_t>(k)));
  std::filesystem::remove_all(dir);
}

TEST(GrainOrder, RestartAfterAReSortContinuesBitForBit) {
  // The checkpoint half-way to landing holds the grains in their order then; the grains re-sort
  // after it (the contacts' list is rebuilt as they pile up), in both runs alike.
  const int n = kLanded / 2;
  auto straight = build();
  for (int i = 0; i < 2 * n; ++i) straight->step();
  const auto path = (temp("checkpoint").string() + ".h5");
  const SceneRecord rec = scene_record(scene());
  long long sorted_before = 0;
  {
    auto first = build();
    for (int i = 0; i < n; ++i) first->step();
    sorted_before = first->reorders();
    write_checkpoint(path, *first, rec);
  }
  auto resumed = build();
  read_checkpoint(path, rec, *resumed);
  resumed->resume();
  for (int i = 0; i < n; ++i) resumed->step();
  std::filesystem::remove(path);
  EXPECT_GT(sorted_before, 0);
  EXPECT_GT(resumed->reorders(), 0);  // re-sorted after the restart
  EXPECT_EQ(straight->reorders(), sorted_before + resumed->reorders());
  const GrainSet& a = straight->system().grains;
  const GrainSet& b = resumed->system().grains;
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.force, b.force);
  EXPECT_TRUE(same_bits(straight->system().fluid->alpha, resumed->system().fluid->alpha));
  EXPECT_EQ(straight->system().fluid->u, resumed->system().fluid->u);
}

TEST(GrainOrder, SameSceneSameBitsAcrossReSorts) {
  auto a = build(), b = build();
  for (int i = 0; i < kLanded; ++i) {
    a->step();
    b->step();
  }
  EXPECT_GT(a->reorders(), 1);
  EXPECT_EQ(a->reorders(), b->reorders());
  EXPECT_EQ(a->system().grains.id, b->system().grains.id);
  EXPECT_EQ(a->system().grains.position, b->system().grains.position);
  EXPECT_EQ(a->system().grains.velocity, b->system().grains.velocity);
}
