// `bedshear render --tracked --roses`: the paper's Figs. 7 and 8 from a run and its analysis, and
// a clear message with exit status 2 when the analysis is missing or names grains the run has not.
#include <gtest/gtest.h>

#include <regex>

#include "io/Hdf5.hpp"
#include "tests/Messages.hpp"
#include "tests/app/Cli.hpp"

using namespace bedshear::test;

namespace {

// A two-grain run whose analysis folder the tests write by hand.
fs::path two_grain_run(const std::string& name) {
  const fs::path out = scratch(name);
  fs::remove_all(out);
  EXPECT_EQ(
      run("run " + write_scene(name + ".toml", scene(out.string())).string() + " --quiet").status,
      0);
  return out;
}

void write_analysis(const fs::path& run_folder, std::int64_t tracked_id) {
  fs::create_directories(run_folder / "analysis");
  bedshear::h5::AtomicFile f((run_folder / "analysis" / "analysis.h5").string());
  f.file().write("tracked/creep/id", std::vector<std::int64_t>{tracked_id});
  std::vector<double> angle, creep;
  for (int k = 0; k < 36; ++k) {
    angle.push_back(-175 + 10.0 * k);
    creep.push_back(k == 13 ? 5.0 : 1.0);  // -45 deg
  }
  f.file().write("contact_angles/angle", angle, 1, "deg");
  f.file().write("contact_angles/creep", creep);
  f.commit();
}

}  // namespace

TEST(CliRender, MissingAnalysisIsAnInputErrorWithTheRemedy) {
  const fs::path out = two_grain_run("bedshear_cli_render_noanalysis");
  const Result r = run("render " + out.string() + " --tracked --out " + (out / "x.png").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, "analysis.h5")) << r.out;
  EXPECT_TRUE(has(r.out, "bedshear analyze")) << r.out;
  const Result frames = run("render " + out.string() + " --roses --frames");
  EXPECT_EQ(frames.status, 2) << frames.out;
  fs::remove_all(out);
}

TEST(CliRender, TrackedGrainNotInTheRunIsAnInputErrorNamingIt) {
  const fs::path out = two_grain_run("bedshear_cli_render_unknown");
  write_analysis(out, 987654);
  const Result r = run("render " + out.string() + " --tracked --out " + (out / "x.png").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, "987654")) << r.out;
  fs::remove_all(out);
}

TEST(CliRender, FiguresFromTheAnalysisAddTheRosesStrip) {
  const fs::path out = two_grain_run("bedshear_cli_render_figures");
  write_analysis(out, 0);
  const fs::path png = out / "fig8.png";
  const Result r = run("render " + out.string() +
                       " --view network --tracked --roses --width 320 --height 240 "
                       "--supersample 1 --out " +
                       png.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_GT(fs::file_size(png), 0U);
  // The printed size: the picture's 320 x 240 and the strip of one rose above it.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(\((\d+) x (\d+),)"))) << r.out;
  EXPECT_EQ(std::stoi(m[1]), 320);
  EXPECT_GT(std::stoi(m[2]), 240);
  fs::remove_all(out);
}
