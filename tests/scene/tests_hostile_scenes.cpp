// Hostile scene files end in one InputError, never in a crash, a hang or a silent wrap-around:
// deep nesting, integers beyond the type they are stored in, degenerate diameter windows and
// sizes no machine can hold.
#include <gtest/gtest.h>

#include <climits>
#include <string>
#include <utility>
#include <vector>

#include "common/Error.hpp"
#include "common/MemoryBudget.hpp"
#include "effects/Registry.hpp"
#include "scene/Build.hpp"
#include "scene/SceneReader.hpp"
#include "tests/Messages.hpp"

using namespace bedshear;
using test::has;

namespace {

const std::string kGenerated = R"(
[domain]
size = [0.02, 0.02, 0.02]
periodic_x = true

[[materials]]
name = "glass"

[[grains]]
species = "s"
material = "glass"
count = 10
diameter = 2e-3
diameter_std = 1e-4
diameter_cut = 2e-4
region_lo = [0.0, 0.002, 0.002]
region_hi = [0.02, 0.018, 0.018]

[effects.gravity]

[run]
dt = 1e-5
coupling_interval = 1
end_time = 0.01
)";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// The InputError's message of reading and building `text`, or "" when it builds.
std::string error_of(const std::string& text) {
  return test::message_of([&] {
    const auto reg = builtin_effects();
    std::vector<std::string> warnings;
    build_simulation(parse_scene(text, "scene.toml", reg), reg, warnings);
  });
}

}  // namespace

TEST(HostileScenes, GeneratedSceneBuilds) {
  EXPECT_EQ(error_of(kGenerated), "");
}

TEST(HostileScenes, DeepArraysAreRefusedBeforeParsing) {
  const std::string deep = "x = " + std::string(10000, '[') + std::string(10000, ']') + "\n";
  const std::string m = error_of(kGenerated + deep);
  EXPECT_TRUE(has(m, "nest 10000 levels deep")) << m;
  EXPECT_TRUE(has(m, "scene.toml:")) << m;
}

TEST(HostileScenes, DeepInlineTablesAreRefusedBeforeParsing) {
  std::string deep = "x = ";
  for (int i = 0; i < 10000; ++i) deep += "{a = ";
  deep += "1" + std::string(10000, '}') + "\n";
  const std::string m = error_of(deep + kGenerated);
  EXPECT_TRUE(has(m, "nest 10000 levels deep")) << m;
  EXPECT_TRUE(has(m, "scene.toml:1")) << m;
}

TEST(HostileScenes, BracketsInStringsAndCommentsDoNotCount) {
  const std::string brackets = std::string(100, '[');
  const std::string text = kGenerated + "# " + brackets + "\n[output]\nfolder = \"" + brackets +
                           "\" # '" + brackets + "\n";
  EXPECT_EQ(error_of(text), "");
}

TEST(HostileScenes, IntegersAreCheckedInTheTypeTheyAreStoredIn) {
  for (const char* v : {"2147483648", "4294967296", "4294967297", "-1"}) {
    const std::string m = error_of(
        replaced(kGenerated, "coupling_interval = 1", std::string("coupling_interval = ") + v));
    EXPECT_TRUE(has(m, "key 'coupling_interval'")) << v << ": " << m;
    EXPECT_TRUE(has(m, "out of bounds [1, 2147483647]")) << v << ": " << m;
  }
  const Scene s =
      parse_scene(replaced(kGenerated, "coupling_interval = 1", "coupling_interval = 2147483647"),
                  "scene.toml", builtin_effects());
  EXPECT_EQ(s.run.coupling_interval, INT_MAX);
}

TEST(HostileScenes, IntegersBeyond64BitsAreRefused) {
  for (const char* v : {"99999999999999999999", "-99999999999999999999", "0x10000000000000000"}) {
    const std::string m2 = error_of(
        replaced(kGenerated, "end_time = 0.01", std::string("end_time = 0.01\nmax_steps = ") + v));
    EXPECT_TRUE(has(m2, "key 'max_steps'")) << v << ": " << m2;
    EXPECT_TRUE(has(m2, "does not fit in 64 bits")) << v << ": " << m2;
  }
}

TEST(HostileScenes, SeedBeyond32BitsIsRefused) {
  // GSL's Mersenne twister keeps 32 bits: 2^32 + 1 would silently be seed 1.
  const std::string m = error_of(replaced(kGenerated, "region_lo", "seed = 4294967297\nregion_lo"));
  EXPECT_TRUE(has(m, "key 'seed'")) << m;
  EXPECT_TRUE(has(m, "out of bounds")) << m;
}

TEST(HostileScenes, DegenerateDiameterWindowIsAnInputErrorNotALoop) {
  for (const char* cut :
       {"diameter_cut = 0.0", "diameter_cut = -0.0", "diameter_cut = 1e-30", ""}) {
    const std::string m = error_of(replaced(kGenerated, "diameter_cut = 2e-4", cut));
    EXPECT_TRUE(has(m, "key 'diameter_cut'")) << cut << ": " << m;
    EXPECT_TRUE(has(m, "cannot be drawn")) << cut << ": " << m;
  }
  // 1.3 % of diameter_std keeps just over 1 % of the Gaussian: accepted, and it terminates.
  EXPECT_EQ(error_of(replaced(kGenerated, "diameter_cut = 2e-4", "diameter_cut = 1.3e-6")), "");
}

TEST(HostileScenes, GrainCountsAreRefusedWithTheMemoryTheyNeed) {
  const std::string m = error_of(replaced(kGenerated, "count = 10", "count = 1000000000000000"));
  EXPECT_TRUE(has(m, "key 'count'")) << m;
  EXPECT_TRUE(has(m, "would need at least")) << m;
  // 1e300 m^3 of 2 mm grains: a count no integer holds, refused before it is rounded.
  const std::string v = error_of(replaced(kGenerated, "count = 10", "solid_volume = 1e300"));
  EXPECT_TRUE(has(v, "key 'solid_volume'")) << v;
  EXPECT_TRUE(has(v, "more than 1e308 grains would need")) << v;
}

TEST(HostileScenes, CountsThatCannotFitTheRegionAreRefusedUpFront) {
  // 10^6 grains of 4.2e-9 m^3 in 4.1e-6 m^3: a solid fraction of 1000.
  const std::string m = error_of(replaced(kGenerated, "count = 10", "count = 1000000"));
  EXPECT_TRUE(has(m, "above the densest random packing")) << m;
}

TEST(HostileScenes, FluidGridsAreRefusedWithTheMemoryTheyNeed) {
  const std::string fluid = replaced(kGenerated, "[effects.gravity]",
                                     "[effects.gravity]\n[effects.fluid]\ncells = [4096, 4096, 2]");
  if (physical_memory_bytes() > 4096.0 * 4096 * 2 * 4000) GTEST_SKIP() << "this machine holds it";
  const std::string m = error_of(fluid);
  EXPECT_TRUE(has(m, "fluid.cells")) << m;
  EXPECT_TRUE(has(m, "4096 x 4096 x 2 cells would need at least")) << m;
}

TEST(HostileScenes, FluidGridsOf2To32CellsAreRefusedWhateverTheMemory) {
  // 4096 x 4096 x 256 = 2^32 cells: more than the grains' 32-bit cell index holds, refused
  // before the memory check (which a machine with 18 TB would pass).
  const std::string m =
      error_of(replaced(kGenerated, "[effects.gravity]",
                        "[effects.gravity]\n[effects.fluid]\ncells = [4096, 4096, 256]"));
  EXPECT_TRUE(has(m, "fluid.cells")) << m;
  EXPECT_TRUE(has(m, "2^32 cells or more")) << m;
}

TEST(HostileScenes, CellsTooElongatedForThePressureSolveAreRefused) {
  // 5 mm cells 20 km long (aspect 4e6): the liquid's operators would be singular to round-off.
  auto fluid = [](const std::string& size) {
    return replaced(replaced(kGenerated, "size = [0.02, 0.02, 0.02]", size), "[effects.gravity]",
                    "[effects.gravity]\n[effects.fluid]\ncells = [1, 4, 4]");
  };
  const std::string m = error_of(fluid("size = [2e4, 0.02, 0.02]"));
  EXPECT_TRUE(has(m, "fluid.cells")) << m;
  EXPECT_TRUE(has(m, "differ by a factor 4e+06, above 1e+06")) << m;
  EXPECT_TRUE(has(m, "remedy: choose cells")) << m;
  EXPECT_EQ(error_of(fluid("size = [500, 0.02, 0.02]")), "");  // aspect 1e5: built
}

TEST(HostileScenes, FineAndOffsetGridsBuildTheirStencils) {
  // The viscous stencil checks that a layer's coefficients agree to round-off, whose size grows
  // with the cells per side and with the box's distance from the origin: 4 000 cells of 5 um,
  // or a box 10 km from the origin, are within the tolerance, not an internal error.
  auto fluid = [](const std::string& cells, const std::string& origin) {
    return replaced(replaced(kGenerated, "periodic_x = true", "periodic_x = true\n" + origin),
                    "[effects.gravity]", "[effects.gravity]\n[effects.fluid]\ncells = " + cells);
  };
  EXPECT_EQ(error_of(fluid("[4, 4000, 4]", "")), "");
  std::string far = fluid("[4, 4, 4]", "origin = [1e4, 0.0, 0.0]");
  far = replaced(far, "region_lo = [0.0,", "region_lo = [1e4,");
  far = replaced(far, "region_hi = [0.02,", "region_hi = [10000.02,");
  EXPECT_EQ(error_of(far), "");
}

TEST(HostileScenes, BoxesAndRegionsFarLargerThanTheirGrainsBuild) {
  // 10 grains of 2 mm in a region 1 km square, in a box 1e300 m long: the placement grid and
  // the neighbour list count their cells in doubles and cap them (a few per grain), instead of
  // converting 1e11 or 1e300 cells to an int.
  std::string wide = replaced(kGenerated, "size = [0.02, 0.02, 0.02]", "size = [1e3, 1e3, 0.02]");
  wide = replaced(wide, "region_hi = [0.02, 0.018, 0.018]", "region_hi = [1e3, 1e3, 0.018]");
  EXPECT_EQ(error_of(wide), "");
  EXPECT_EQ(
      error_of(replaced(kGenerated, "size = [0.02, 0.02, 0.02]", "size = [1e300, 0.02, 0.02]")),
      "");
}

TEST(HostileScenes, LongDottedKeysAreRefusedBeforeParsing) {
  std::string key = "x";
  for (int i = 0; i < 300000; ++i) key += ".x";
  const std::string m = error_of(kGenerated + key + " = 1\n");
  EXPECT_TRUE(has(m, "nest 300001 levels deep")) << m.substr(0, 300);
  // Dots in numbers and in the values of keys are no nesting.
  EXPECT_EQ(error_of(replaced(
                kGenerated, "[run]",
                "[run] # a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r.s.t.u.v.w.x.y.z.a.b.c.d.e.f.g.h")),
            "");
}

TEST(HostileScenes, NonFiniteNumbersNameWhatToWrite) {
  // Unbounded keys (region corners, the lid's schedule) have no range to quote: the remedy asks
  // for a finite number in the key's unit; bounded ones add the range.
  for (const char* v : {"nan", "inf", "-inf"}) {
    const std::string corner =
        error_of(replaced(kGenerated, "region_lo = [0.0,", std::string("region_lo = [") + v + ","));
    EXPECT_TRUE(has(corner, "key 'region_lo'")) << v << ": " << corner;
    EXPECT_TRUE(has(corner, "is not a finite number")) << v << ": " << corner;
    EXPECT_TRUE(has(corner, "remedy: write a finite number (m)")) << v << ": " << corner;
    const std::string dt = error_of(replaced(kGenerated, "dt = 1e-5", std::string("dt = ") + v));
    EXPECT_TRUE(has(dt, "key 'dt'")) << v << ": " << dt;
    EXPECT_TRUE(has(dt, "remedy: write a finite number > 0 (s)")) << v << ": " << dt;
  }
}

TEST(HostileScenes, RunsLongerThanTheClockCountsAreRefused) {
  // t = step x dt is exact below 2^53 steps: 1e-300 s steps or a 1e300 s run would overflow the
  // step count, not run.
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"dt = 1e-5", "dt = 1e-300"}, {"end_time = 0.01", "end_time = 1e300"}}) {
    const std::string m = error_of(replaced(kGenerated, from, to));
    EXPECT_TRUE(has(m, "key 'end_time'")) << to << ": " << m;
    EXPECT_TRUE(has(m, "more than the clock counts exactly")) << to << ": " << m;
    EXPECT_TRUE(has(m, "remedy: choose end_time <=")) << to << ": " << m;
  }
  // 2^53 steps of 1e-5 s is 9e10 s: a long run is not refused.
  EXPECT_EQ(error_of(replaced(kGenerated, "end_time = 0.01", "end_time = 9e10")), "");
}
