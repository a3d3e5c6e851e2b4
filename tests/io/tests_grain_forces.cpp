// Snapshots hold what docs/output.md lists, and nothing else, for a scene with every effect;
// the per-grain force components match independent values.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <regex>
#include <set>
#include <sstream>

#include "io/Hdf5.hpp"
#include "io/Snapshot.hpp"
#include "tests/io/RunScene.hpp"

using namespace bedshear;
namespace fs = std::filesystem;

namespace {

const std::string kEveryEffect = R"(
[domain]
size = [0.012, 0.012, 0.012]
lid_velocity = [[0.0, 0.01]]
[[materials]]
name = "glass"
[[grains]]
species = "bed"
material = "glass"
positions = [[0.006, 0.006, 0.0009]]
diameters = [2e-3]
fixed = true
[[grains]]
species = "free"
material = "glass"
positions = [[0.006, 0.006, 0.0028], [0.003, 0.003, 0.008]]
diameters = [2e-3]
[effects.gravity]
[effects.contacts]
[effects.walls]
[effects.fluid]
cells = [4, 4, 4]
[effects.void_fraction]
[effects.drag]
[effects.pressure_gradient]
[effects.viscous_force]
[effects.virtual_mass]
[run]
dt = 1e-6
coupling_interval = 20
end_time = 2e-4
)";

void datasets(const h5::File& f, const std::string& group, std::set<std::string>& out) {
  for (const auto& c : f.children(group)) {
    const std::string name = group == "/" ? c : group + "/" + c;
    const auto below = f.children(name);
    if (below.empty())
      out.insert(name);
    else
      datasets(f, name, out);
  }
}

// Every `name` in the first column of the "Snapshot layout" table of docs/output.md.
std::set<std::string> documented() {
  std::ifstream in(std::string(BEDSHEAR_DOCS) + "/output.md");
  std::string line;
  bool table = false;
  std::set<std::string> names;
  const std::regex tick("`([^`]+)`");
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) table = line == "## Snapshot layout";
    if (!table || line.rfind("| `", 0) != 0) continue;
    const std::string first = line.substr(1, line.find('|', 1) - 1);
    for (std::sregex_iterator m(first.begin(), first.end(), tick), end; m != end; ++m)
      if ((*m)[1].str()[0] != '@') names.insert((*m)[1].str());
  }
  return names;
}

}  // namespace

TEST(SnapshotDatasets, EveryEffectGivesExactlyTheDocumentedDatasets) {
  const test::FinishedRun r = test::run_scene(kEveryEffect, "bedshear_test_every_effect");
  const auto files = list_snapshots(r.dir.string());
  ASSERT_FALSE(files.empty());
  std::set<std::string> written;
  datasets(h5::File::open(files.back()), "/", written);
  const std::set<std::string> docs = documented();
  ASSERT_GT(docs.size(), 20u);
  for (const auto& d : docs) EXPECT_TRUE(written.count(d)) << d << " is documented, not written";
  for (const auto& w : written) EXPECT_TRUE(docs.count(w)) << w << " is written, not documented";
  fs::remove_all(r.dir);
}

// The parts at both snapshots: the weight is m g; F_c is the grain-grain plus the wall part;
// the parts add up to the applied force (m g + F_c + F_fp = m a, F_fp holding the virtual
// mass's implicit part -m_a a, the applied force being (m + m_a) a). At t = 0 (grains at rest,
// so no damping) the contact parts are Hertz's 4/3 E* sqrt(R*) d^1.5 for the overlaps placed:
// the held grain 0.1 mm into the floor (R* = R) and the free grain 0.1 mm into it (R* = R/2),
// E* = E / (2 (1 - nu^2)); and the still liquid's pressure force is the buoyancy rho_f V g.
TEST(SnapshotDatasets, ForceComponentsMatchTheirFormulas) {
  const test::FinishedRun r = test::run_scene(kEveryEffect, "bedshear_test_force_parts");
  const GrainSet& g = r.sim->system().grains;
  const double rho_f = r.sim->system().fluid->density;
  const double m = 2500.0 * 4.0 / 3.0 * std::numbers::pi * 1e-9, V = m / 2500.0;
  const double m_a = 0.5 * rho_f * V;
  const auto files = list_snapshots(r.dir.string());
  ASSERT_EQ(files.size(), 2u);
  for (const auto& file : files) {
    const Snapshot s = read_snapshot(file);
    const h5::File f = h5::File::open(file);
    const auto gravity = f.read_vec3("grains/force_gravity");
    const auto total = f.read_vec3("grains/force");
    const auto walls = f.read_vec3("grains/force_contact_walls");
    const auto grains = f.read_vec3("grains/force_contact_grains");
    ASSERT_EQ(s.grains.force_contact.size(), g.size());
    ASSERT_EQ(s.grains.force_fluid.size(), g.size());
    for (std::size_t i = 0; i < g.size(); ++i) {
      // Each part is the change of the total across its effect: exact to the total's rounding.
      const double scale =
          9.81 * m + norm(s.grains.force_contact[i]) + norm(s.grains.force_fluid[i]);
      EXPECT_NEAR(gravity[i].z, -9.81 * m, 4 * std::numeric_limits<double>::epsilon() * scale);
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(s.grains.force_contact[i][a], grains[i][a] + walls[i][a], 1e-12);
        if (g.fixed[i] == GrainSet::kFree) {
          EXPECT_NEAR(gravity[i][a] + s.grains.force_contact[i][a] + s.grains.force_fluid[i][a],
                      m / (m + m_a) * total[i][a], 1e-12 * (1 + std::fabs(total[i][a])));
        }
      }
    }
    if (s.time > 0) continue;
    const double Es = 0.46e9 / (2 * (1 - 0.245 * 0.245)), d15 = std::pow(1e-4, 1.5);
    const double floor = 4.0 / 3.0 * Es * std::sqrt(1e-3) * d15;
    const double pair = 4.0 / 3.0 * Es * std::sqrt(0.5e-3) * d15;
    EXPECT_NEAR(walls[0].z, floor, 1e-9 * floor);
    EXPECT_NEAR(grains[0].z, -pair, 1e-9 * pair);
    EXPECT_NEAR(grains[1].z, pair, 1e-9 * pair);
    const auto pressure = f.read_vec3("grains/force_pressure");
    for (std::size_t i = 0; i < g.size(); ++i)
      EXPECT_NEAR(pressure[i].z, rho_f * V * 9.81, 1e-6 * rho_f * V * 9.81);
  }
  fs::remove_all(r.dir);
}

// A grain moving at a prescribed velocity U through still liquid that does not feel it (no
// void fraction, one-way drag): the drag is exactly Stokes' -3 pi mu d U, and the pressure force
// of the still liquid is the buoyancy rho_f V g.
TEST(SnapshotDatasets, DragOnAPrescribedGrainIsStokesDrag) {
  const test::FinishedRun r = test::run_scene(R"(
[domain]
size = [0.02, 0.01, 0.01]
lid = false
[[materials]]
name = "glass"
[[grains]]
species = "s"
material = "glass"
positions = [[0.005, 0.005, 0.005]]
diameters = [1e-3]
velocities = [[0.002, 0.0, 0.0]]
prescribed = true
[effects.gravity]
[effects.fluid]
cells = [8, 4, 4]
[effects.drag]
law = "stokes"
two_way = false
[effects.pressure_gradient]
[run]
dt = 1e-5
coupling_interval = 10
end_time = 1e-3
)",
                                              "bedshear_test_stokes_drag");
  const h5::File f = h5::File::open(list_snapshots(r.dir.string()).back());
  const Vec3 drag = f.read_vec3("grains/force_drag").at(0);
  const Vec3 pressure = f.read_vec3("grains/force_pressure").at(0);
  const double mu = 0.651, rho_f = 931, d = 1e-3, U = 0.002;
  const double V = std::numbers::pi / 6 * d * d * d;
  EXPECT_NEAR(drag.x, -3 * std::numbers::pi * mu * d * U,
              1e-12 * 3 * std::numbers::pi * mu * d * U);
  EXPECT_NEAR(drag.z, 0.0, 1e-15);
  EXPECT_NEAR(pressure.z, rho_f * V * 9.81, 1e-6 * rho_f * V * 9.81);
  EXPECT_NEAR(r.sim->system().grains.position[0].x, 0.005 + U * 1e-3, 1e-15);
  fs::remove_all(r.dir);
}
