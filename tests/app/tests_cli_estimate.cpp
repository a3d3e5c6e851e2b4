// `bedshear estimate` and the cost model's line of `bedshear run`: the JSON a workflow reads, its
// options and their errors, and a short real run whose measured CPU time lies within the factor
// that docs/campaigns.md states of the estimate.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <regex>

#include "scene/CostModel.hpp"
#include "tests/app/Cli.hpp"

using namespace bedshear::test;

namespace {

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

double field(const std::string& json, const std::string& key) {
  std::smatch m;
  const std::regex re("\"" + key + "\": ([-0-9.e+]+)");
  if (!std::regex_search(json, m, re)) ADD_FAILURE() << key << " not in " << json;
  return m.empty() ? 0.0 : std::stod(m[1]);
}

double children_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// About 170 glass grains generated above each other in a 12 x 12 mm periodic box under the
// paper's liquid, 4 x 4 x 10 cells: they fall and settle within the run.
std::string bed(const std::string& out, double end) {
  return "[domain]\nsize = [0.012, 0.012, 0.03]\nperiodic_x = true\nperiodic_y = true\n"
         "[[materials]]\nname = \"glass\"\ndensity = 2500.0\nyoungs_modulus = 0.46e9\n"
         "poisson_ratio = 0.245\nrestitution = 0.051\nfriction = 0.6\n"
         "[[grains]]\nspecies = \"large\"\nmaterial = \"glass\"\nsolid_volume = 4e-7\n"
         "diameter = 3e-3\nregion_lo = [0.0, 0.0, 0.0]\nregion_hi = [0.012, 0.012, 0.012]\n"
         "seed = 1\n[[grains]]\nspecies = \"small\"\nmaterial = \"glass\"\nsolid_volume = 6e-7\n"
         "diameter = 2e-3\nregion_lo = [0.0, 0.0, 0.012]\nregion_hi = [0.012, 0.012, 0.03]\n"
         "seed = 2\n[effects.gravity]\n[effects.contacts]\n[effects.walls]\n"
         "[effects.fluid]\ndensity = 931.0\nviscosity = 0.651\ncells = [4, 4, 10]\n"
         "[effects.void_fraction]\nkernel = \"gaussian\"\n[effects.drag]\n"
         "[effects.pressure_gradient]\n[effects.viscous_force]\n[effects.virtual_mass]\n"
         "[run]\ndt = 1e-6\ncoupling_interval = 50\nend_time = " +
         std::to_string(end) + "\n[output]\nfolder = \"" + out + "\"\nsnapshot_interval = 1.0\n";
}

}  // namespace

TEST(CliEstimate, JsonGivesTheModelOfTheScenesGrains) {
  const fs::path p = write_scene("estimate.toml", scene(scratch("bedshear_estimate").string()));
  const Result r = run("estimate " + p.string() + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  // Two grains, 2e-4 s of 1e-6 s steps in loops of 10, no liquid.
  EXPECT_EQ(field(r.out, "grains"), 2);
  EXPECT_EQ(field(r.out, "cells"), 0);
  EXPECT_EQ(field(r.out, "dem_steps"), 200);
  EXPECT_EQ(field(r.out, "fluid_steps"), 0);
  const bedshear::CostConstants c;
  EXPECT_NEAR(field(r.out, "wall_seconds"), 200 * 2 * c.grain_step, 1e-5 * 200 * 2 * c.grain_step);
  EXPECT_NEAR(field(r.out, "peak_memory_bytes"), c.base_bytes + 2 * c.grain_bytes,
              1e-5 * c.base_bytes);
  // --grains stands in for the scene's grains, --end-time for its end.
  const Result g = run("estimate " + p.string() + " --json --grains 5000 --end-time 1e-3");
  ASSERT_EQ(g.status, 0) << g.out;
  EXPECT_EQ(field(g.out, "grains"), 5000);
  EXPECT_EQ(field(g.out, "dem_steps"), 1000);
}

TEST(CliEstimate, BadOptionsAreExitTwo) {
  const fs::path p = write_scene("estimate_bad.toml", scene(scratch("bedshear_estimate").string()));
  const Result g = run("estimate " + p.string() + " --grains -3");
  EXPECT_EQ(g.status, 2) << g.out;
  EXPECT_TRUE(has(g.out, "--grains: -3 is negative")) << g.out;
  EXPECT_TRUE(has(g.out, "remedy:")) << g.out;
  const Result t = run("estimate " + p.string() + " --end-time 0");
  EXPECT_EQ(t.status, 2) << t.out;
  EXPECT_TRUE(has(t.out, "--end-time")) << t.out;
}

TEST(CliEstimate, MissingSnapshotNeedsGrains) {
  std::string s = scene(scratch("bedshear_estimate_snap").string());
  s.replace(s.find("positions"), s.find("diameters = [3e-3]\n") + 19 - s.find("positions"),
            "from_snapshot = \"/nonexistent/000001.h5\"\n");
  const fs::path p = write_scene("estimate_snap.toml", s);
  const Result r = run("estimate " + p.string() + " --json");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, "from_snapshot")) << r.out;
  const Result g = run("estimate " + p.string() + " --json --grains 40");
  EXPECT_EQ(g.status, 0) << g.out;
  EXPECT_EQ(field(g.out, "grains"), 40);
}

TEST(CliEstimate, RunPrintsTheModelBeforeItsFirstStep) {
  const fs::path out = scratch("bedshear_estimate_run");
  fs::remove_all(out);
  const Result r = run("run " + write_scene("estimate_run.toml", scene(out.string())).string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto model = r.out.find("bedshear: cost model: wall time ~ ");
  ASSERT_NE(model, std::string::npos) << r.out;
  EXPECT_LT(model, r.out.find("bedshear: estimated wall time of the run")) << r.out;
  EXPECT_LT(model, r.out.find("\nt = ")) << r.out;  // the first progress line
  EXPECT_TRUE(has(r.out, "2 grains, 0 cells, 200 DEM steps, 0 fluid steps")) << r.out;
  EXPECT_TRUE(has(r.out, "peak memory ")) << r.out;
}

// The stated factor (docs/campaigns.md, "How good the estimate is"): a short real run's CPU
// time lies within 3x of the model's estimate either way. CPU time, not wall time: the
// constants are for a core of its own, and the tests share the machine.
TEST(CliEstimate, ShortRunTakesWhatTheModelSaysWithinAFactorOfThree) {
#ifdef BEDSHEAR_SANITIZED
  GTEST_SKIP() << "the model's constants are for the optimised build, not a sanitized one "
                  "(3 to 5 times slower)";
#endif
  const fs::path out = scratch("bedshear_estimate_timed");
  fs::remove_all(out);
  const fs::path p = write_scene("estimate_timed.toml", bed(out.string(), 0.03));
  const Result e = run("estimate " + p.string() + " --json");
  ASSERT_EQ(e.status, 0) << e.out;
  const double estimate = field(e.out, "wall_seconds");
  const double before = children_cpu_seconds();
  const Result r = run("run " + p.string() + " --quiet");
  const double measured = children_cpu_seconds() - before;
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_GT(measured, estimate / 3) << "estimate " << estimate << " s";
  EXPECT_LT(measured, estimate * 3) << "estimate " << estimate << " s";
  RecordProperty("measured_cpu_s", std::to_string(measured));
  RecordProperty("estimated_s", std::to_string(estimate));
}
