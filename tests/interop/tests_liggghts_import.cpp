// Import of real LIGGGHTS 3.8 output: the dumps in data/ (README.md there says how they were
// made) of the twenty grains of data/small_bed.toml settling on the floor, step 0 and 0.25 s.
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "common/Error.hpp"
#include "interop/LiggghtsImport.hpp"
#include "io/Snapshot.hpp"
#include "scene/Build.hpp"
#include "scene/SceneReader.hpp"

namespace bedshear {
namespace {

namespace fs = std::filesystem;
const std::string kData = BEDSHEAR_INTEROP_DATA;
constexpr long long kLast = 250000;  // the last dump's timestep

struct Imported {
  Scene scene;
  ImportSettings settings;
  ImportedFrame first, last;
};

const Imported& imported() {
  static const Imported run = [] {
    const EffectRegistry reg = builtin_effects();
    Imported r;
    r.scene = read_scene(kData + "/small_bed.toml", reg);
    r.settings = import_settings(r.scene, reg);
    auto frame = [&](long long step) {
      const std::string s = std::to_string(step);
      const auto a = read_dump_file(kData + "/atoms_" + s + ".dump");
      const auto c = read_dump_file(kData + "/contacts_" + s + ".dump");
      return import_frame(a.at(0), &c.at(0), r.settings);
    };
    r.first = frame(0);
    r.last = frame(kLast);
    return r;
  }();
  return run;
}

double mass(double radius) {
  return 2500.0 * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;  // the scene's glass
}

TEST(LiggghtsImport, TheDumpsHoldTheGrainsTheScenePlaces) {
  const Imported& r = imported();
  std::vector<std::string> warnings;
  const auto sim = build_simulation(r.scene, builtin_effects(), warnings);
  const GrainSet& g = sim->system().grains;
  const GrainsSnapshot& a = r.first.snapshot.grains;
  ASSERT_EQ(a.id.size(), 20u);
  ASSERT_EQ(g.size(), 20u);
  double v_scene = 0, v_dump = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const auto k = static_cast<std::size_t>(g.id[i]);  // the dump's rows are by id from 0
    EXPECT_EQ(a.id[k], g.id[i]);
    EXPECT_EQ(a.species[k], g.species[i]);
    // The deck's data file keeps 17 digits, the dumps 12: 1e-12 of a few mm.
    EXPECT_NEAR(a.radius[k], g.radius[i], 1e-14);
    EXPECT_NEAR(norm(a.position[k] - g.position[i]), 0, 1e-13);
    v_scene += 4.0 / 3.0 * std::numbers::pi * std::pow(g.radius[i], 3);
    v_dump += 4.0 / 3.0 * std::numbers::pi * std::pow(a.radius[k], 3);
  }
  EXPECT_NEAR(v_dump / v_scene, 1, 1e-11);
  EXPECT_EQ(r.first.snapshot.species_names, (std::vector<std::string>{"large", "small"}));
  EXPECT_TRUE(r.first.snapshot.contacts.i.empty());  // placed without overlaps
  EXPECT_DOUBLE_EQ(r.last.snapshot.time, 0.25);
}

// At rest, the contacts of each grain off the floor carry its weight: Sum F_pairs (the local
// dump alone) = -m g (m from the dumped radius and the scene's density). Tolerance 2e-2 m g: the
// grains' residual acceleration. The bed is still (every speed below 1e-5 m/s, checked), but its
// stiff contacts keep vibrating at tiny amplitude: LIGGGHTS's own total force f reaches
// 1.3e-2 m g on some grains of this bed (checked below 2e-2).
TEST(LiggghtsImport, ContactsOfEachRestingGrainBalanceItsWeight) {
  const ImportedFrame& f = imported().last;
  const GrainsSnapshot& g = f.snapshot.grains;
  const double gz = 9.81;
  double weight = 0, floor = 0, residual = 0;
  int above_floor = 0;
  for (std::size_t i = 0; i < g.id.size(); ++i) {
    const double w = mass(g.radius[i]) * gz;
    weight += w;
    residual += norm(f.force[i]);
    EXPECT_LT(norm(g.velocity[i]), 1e-5) << "grain " << g.id[i] << " is not at rest";
    EXPECT_LT(norm(f.force[i]), 2e-2 * w) << "grain " << g.id[i];
    floor += f.force_contact_walls[i].z;
    if (g.position[i].z - g.radius[i] <= 0) continue;  // on the floor: the wall carries it too
    ++above_floor;
    const Vec3 pairs = f.force_contact_grains[i];
    EXPECT_NEAR(pairs.z, w, 2e-2 * w) << "grain " << g.id[i];
    EXPECT_NEAR(std::hypot(pairs.x, pairs.y), 0, 2e-2 * w) << "grain " << g.id[i];
  }
  EXPECT_GE(above_floor, 10);
  // The floor carries the bed: the walls' share of f - m g, up to the residual forces.
  EXPECT_NEAR(floor, weight, residual + 1e-9 * weight);
  EXPECT_GE(f.snapshot.contacts.i.size(), 30u);
}

TEST(LiggghtsImport, TheRunFolderReadsBackAsSnapshots) {
  const fs::path dir = fs::temp_directory_path() / "bedshear_import_small_bed";
  fs::remove_all(dir);
  ImportRequest req;
  req.atom_files = {kData + "/atoms_" + std::to_string(kLast) + ".dump",
                    kData + "/atoms_0.dump"};  // in any order: frames go by timestep
  req.contact_files = {kData + "/contacts_0.dump",
                       kData + "/contacts_" + std::to_string(kLast) + ".dump"};
  req.settings = imported().settings;
  req.folder = dir.string();
  const ImportReport rep = import_liggghts(req);
  EXPECT_EQ(rep.snapshots, 2u);
  EXPECT_TRUE(rep.notes.empty());
  const auto files = list_snapshots(dir.string());
  ASSERT_EQ(files.size(), 2u);
  const Snapshot s = read_snapshot(files[1]);
  EXPECT_DOUBLE_EQ(s.time, 0.25);
  const ContactsSnapshot& c = imported().last.snapshot.contacts;
  ASSERT_EQ(s.contacts.i.size(), c.i.size());
  for (std::size_t k = 0; k < c.i.size(); ++k) {
    EXPECT_GT(s.contacts.i[k], s.contacts.j[k]);
    // The contact point lies within both grains (LIGGGHTS's contactPoint, min image in x, y).
    for (const std::int64_t id : {s.contacts.i[k], s.contacts.j[k]}) {
      const auto n = static_cast<std::size_t>(id);
      Vec3 d = s.contacts.point[k] - s.grains.position[n];
      for (int a = 0; a < 2; ++a) d[a] -= 0.007 * std::round(d[a] / 0.007);
      EXPECT_LE(norm(d), s.grains.radius[n]);
    }
  }
  EXPECT_TRUE(fs::exists(dir / "run.xmf"));
  // A second import into the same folder is refused unless told to overwrite.
  EXPECT_THROW(import_liggghts(req), InputError);
  req.overwrite = true;
  EXPECT_NO_THROW(import_liggghts(req));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace bedshear
