// The cost model (scene/CostModel.hpp) against its documented formula, evaluated here by hand
// with round constants: the run's size from the scene (steps of the time loop, cells of the
// fluid), the wall time and the peak memory.
#include <gtest/gtest.h>

#include "effects/Registry.hpp"
#include "scene/CostModel.hpp"
#include "scene/SceneReader.hpp"

using namespace bedshear;

namespace {

Scene scene(const std::string& extra_effects, const std::string& run) {
  const std::string text =
      "[domain]\nsize = [0.01, 0.01, 0.02]\n[[materials]]\nname = \"glass\"\n"
      "[[grains]]\nspecies = \"s\"\nmaterial = \"glass\"\n"
      "positions = [[0.005, 0.005, 0.0016]]\ndiameters = [3e-3]\n"
      "[effects.gravity]\n[effects.contacts]\n[effects.walls]\n" +
      extra_effects + "[run]\n" + run + "[output]\nfolder = \"out/cost\"\n";
  return parse_scene(text, "cost.toml", builtin_effects());
}

// Round constants, so that the expected numbers below are exact sums written out.
CostConstants round_constants() {
  CostConstants c;
  c.grain_step = 1e-7;
  c.cell_step = 1e-6;
  c.coupled_grain_step = 2e-6;
  c.base_bytes = 3e7;
  c.grain_bytes = 1e3;
  c.cell_bytes = 4e3;
  c.coupled_grain_bytes = 5e3;
  return c;
}

const std::string kLiquid = "[effects.fluid]\ncells = [4, 5, 6]\n[effects.void_fraction]\n";

}  // namespace

TEST(CostModel, SizeOfALiquidRunIsItsLoopCountTimesItsSteps) {
  // 0.01 s in fluid steps of 50 x 1e-6 s: 200 fluid steps, 10 000 DEM steps, 4 x 5 x 6 cells.
  const RunSize s =
      run_size(scene(kLiquid, "dt = 1e-6\ncoupling_interval = 50\nend_time = 0.01\n"), 1000, 0.0);
  EXPECT_EQ(s.grains, 1000U);
  EXPECT_EQ(s.cells, 120U);
  EXPECT_EQ(s.fluid_steps, 200.0);
  EXPECT_EQ(s.dem_steps, 10000.0);
}

TEST(CostModel, RestartCountsOnlyWhatIsLeftAndMaxStepsCaps) {
  const std::string run = "dt = 1e-6\ncoupling_interval = 50\nend_time = 0.01\n";
  EXPECT_EQ(run_size(scene(kLiquid, run), 10, 0.004).fluid_steps, 120.0);  // (0.01 - 0.004) / 5e-5
  EXPECT_EQ(run_size(scene(kLiquid, run + "max_steps = 7\n"), 10, 0.0).dem_steps, 350.0);
}

TEST(CostModel, WallTimeAndMemoryFollowTheFormula) {
  RunSize s;
  s.grains = 1000;
  s.cells = 120;
  s.dem_steps = 1e4;
  s.fluid_steps = 200;
  const CostEstimate e = estimate_cost(s, round_constants());
  // n_dem N c_grain = 1e4 * 1000 * 1e-7
  EXPECT_NEAR(e.grain_seconds, 1.0, 1e-12);
  // n_fluid (M c_cell + N c_coupled_grain) = 200 * (120 * 1e-6 + 1000 * 2e-6)
  EXPECT_NEAR(e.liquid_seconds, 0.424, 1e-12);
  EXPECT_NEAR(e.wall_seconds(), 1.424, 1e-12);
  // b_base + N b_grain + M b_cell + N b_coupled_grain = 3e7 + 1e6 + 4.8e5 + 5e6
  EXPECT_DOUBLE_EQ(e.peak_bytes, 3.648e7);
}

TEST(CostModel, GrainsAloneHaveNoLiquidTerm) {
  const Scene dry = scene("", "dt = 1e-6\ncoupling_interval = 100\nend_time = 0.02\n");
  const RunSize s = run_size(dry, 500, 0.0);
  EXPECT_EQ(s.cells, 0U);
  EXPECT_EQ(s.fluid_steps, 0.0);
  EXPECT_EQ(s.dem_steps, 20000.0);
  const CostEstimate e = estimate_cost(s, round_constants());
  EXPECT_EQ(e.liquid_seconds, 0.0);
  EXPECT_NEAR(e.grain_seconds, 20000 * 500 * 1e-7, 1e-12);
  EXPECT_DOUBLE_EQ(e.peak_bytes, 3e7 + 500 * 1e3);
}

TEST(CostModel, DurationsAreReadable) {
  EXPECT_EQ(format_duration(42.4), "42s");
  EXPECT_EQ(format_duration(192), "3m12s");
  EXPECT_EQ(format_duration(3 * 3600 + 720), "3h12m");
  EXPECT_EQ(format_duration(46 * 86400.0), "46.0 days");
  EXPECT_EQ(format_duration(1e300), "3.17e+292 years");  // not 300 digits of days
}
