// `bedshear analyze` at the command line: bad input is exit status 2 with a message naming
// what is wrong and what to do; a run with liquid and contacts gives every output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/Hdf5.hpp"
#include "tests/app/Cli.hpp"

using namespace bedshear::test;

namespace {

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Two glass grains under a liquid; `extra` replaces nothing, `drop` removes one effect line.
std::string liquid_scene(const std::string& out, const std::string& drop = "") {
  std::string s = scene(out, "", 1e-6, 4e-4);
  s.replace(s.find("[run]"), 5,
            "[effects.fluid]\ncells = [4, 4, 8]\n[effects.void_fraction]\n[effects.drag]\n[run]");
  if (!drop.empty()) s.erase(s.find(drop), drop.size());
  return s;
}

std::string text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path ran(const std::string& name, const std::string& text) {
  const fs::path out = scratch("bedshear_analyze_" + name);
  fs::remove_all(out);
  const Result r = run("run " + write_scene(name + ".toml", text).string() + " --quiet");
  EXPECT_EQ(r.status, 0) << r.out;
  return out;
}

}  // namespace

TEST(CliAnalyze, MissingFolderIsExitTwo) {
  const Result r = run("analyze /nonexistent/run --no-plots");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, "no such folder")) << r.out;
  EXPECT_TRUE(has(r.out, "remedy: give a run's output folder")) << r.out;
}

TEST(CliAnalyze, FolderWithoutSnapshotsIsExitTwo) {
  const fs::path empty = scratch("bedshear_analyze_empty");
  fs::create_directories(empty);
  const Result r = run("analyze " + empty.string() + " --no-plots");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, "no snapshots in this folder")) << r.out;
}

TEST(CliAnalyze, RunWithoutLiquidIsExitTwo) {
  const fs::path out = scratch("bedshear_analyze_dry");
  fs::remove_all(out);
  ASSERT_EQ(run("run " + write_scene("dry.toml", scene(out.string())).string() + " --quiet").status,
            0);
  const Result r = run("analyze " + out.string() + " --no-plots");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, "the run has no liquid")) << r.out;
  EXPECT_TRUE(has(r.out, "[effects.fluid]")) << r.out;
}

TEST(CliAnalyze, RunWithoutContactsIsExitTwo) {
  const fs::path out =
      ran("nocontacts",
          liquid_scene(scratch("bedshear_analyze_nocontacts").string(), "[effects.contacts]\n"));
  const Result r = run("analyze " + out.string() + " --no-plots");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, "the run has no grain contacts")) << r.out;
}

TEST(CliAnalyze, EmptyTimeWindowAndBadOptionsAreExitTwo) {
  const fs::path out = ran("window", liquid_scene(scratch("bedshear_analyze_window").string()));
  Result r = run("analyze " + out.string() + " --from 5 --to 6 --no-plots");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, "no snapshot in [5, 6] s; the run's 5 snapshots span 0 to 0.0004 s"))
      << r.out;
  r = run("analyze " + out.string() + " --from 2e-4 --to 1e-4 --no-plots");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, "is empty")) << r.out;
  r = run("analyze " + out.string() + " --bin-width 0 --no-plots");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, "--bin-width: 0 is not a finite number > 0")) << r.out;
  // Bin counts are ints: a bin of 1e-300 d, or 2e9 angle bins, would overflow or exhaust memory.
  r = run("analyze " + out.string() + " --bin-width 1e-300 --no-plots");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, "--bin-width: 1e-300 d is outside [0.001, 1000] d")) << r.out;
  r = run("analyze " + out.string() + " --angle-bins 2000000000 --no-plots");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, "--angle-bins: 2000000000 is above 3600")) << r.out;
  r = run("analyze " + out.string() + " --large-species boulders --no-plots");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, "choose one of: s")) << r.out;
}

TEST(CliAnalyze, RunWithLiquidAndContactsWritesEveryFile) {
  const fs::path out = ran("full", liquid_scene(scratch("bedshear_analyze_full").string()));
  const fs::path dir = scratch("bedshear_analyze_full_out");
  const Result r =
      run("analyze " + out.string() + " --out " + dir.string() + " --from 5e-5 --no-plots --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"analysis.h5", "profiles.csv", "scalars.csv", "summary.md"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_TRUE(has(r.out, "fewer than two species")) << r.out;
  const bedshear::h5::File h = bedshear::h5::File::open((dir / "analysis.h5").string());
  EXPECT_EQ(h.attribute_text("profiles/all/phi", "unit"), "-");
  EXPECT_EQ(h.attribute_text("profiles/all/vx", "unit"), "m/s");
  EXPECT_EQ(h.attribute_text("scalars/z_s", "unit"), "m");
  EXPECT_EQ(h.read_real("maps/time").size(), 4u);  // the snapshots at 1e-4 .. 4e-4 s
  EXPECT_TRUE(has(text(dir / "summary.md"), "4 snapshots from t = 0.0001 s to 0.0004 s"))
      << text(dir / "summary.md");
  // Deterministic: a second analysis writes the same numbers to the bit.
  const fs::path again = scratch("bedshear_analyze_full_again");
  ASSERT_EQ(run("analyze " + out.string() + " --out " + again.string() +
                " --from 5e-5 --no-plots --quiet")
                .status,
            0);
  for (const char* f : {"profiles.csv", "scalars.csv", "summary.md"})
    EXPECT_EQ(text(dir / f), text(again / f)) << f;
}
