// The command line as a user meets it: exit status 2 and no output for bad input; a run killed
// at any moment leaves every snapshot written before it readable; progress lines off-terminal.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "io/Snapshot.hpp"
#include "tests/app/Cli.hpp"

using namespace bedshear::test;
namespace fs = std::filesystem;

namespace {

void expect_input_error(const std::string& text, const std::string& needle) {
  const fs::path out = scratch("bedshear_cli_out_bad");
  fs::remove_all(out);
  const fs::path p = write_scene("bad.toml", text);
  const Result r = run("run " + p.string() + " --output " + out.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(needle), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("remedy"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out)) << "bad input must write nothing";
}

}  // namespace

TEST(Cli, BadInputExitsWithStatusTwoAndWritesNothing) {
  const std::string o = "unused";
  expect_input_error(scene(o, "restitution = 1.2"), "out of bounds");
  expect_input_error(scene(o, "restitusion = 0.5"), "did you mean 'restitution'");
  expect_input_error(scene(o, "friction = \"x\""), "expected a number");
  expect_input_error(scene(o) + "[effects.gravty]\n", "did you mean 'gravity'");
  expect_input_error(scene(o, "density = [1"), "malformed TOML");
  // A step far above the Hertz stability bound of 3 mm glass grains.
  expect_input_error(scene(o, "", 1e-3), "stability bound");
}

TEST(Cli, MissingSceneFileExitsTwo) {
  const Result r = run("run no_such_scene.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("no_such_scene.toml"), std::string::npos) << r.out;
}

TEST(Cli, UnwritableOutputFolderExitsTwo) {
  // A folder below a regular file can never be created, whoever runs the test.
  const fs::path blocker = write_scene("blocker", "not a folder");
  const fs::path p = write_scene("ok.toml", scene((blocker / "out").string()));
  const Result r = run("run " + p.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("cannot write to output folder"), std::string::npos) << r.out;
}

TEST(Cli, ProgressIsPlainLinesWhenNotATerminal) {
  const fs::path out = scratch("bedshear_cli_progress");
  fs::remove_all(out);
  const fs::path p = write_scene("progress.toml", scene(out.string()));
  const Result r = run("run " + p.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("steps/s"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\r'), std::string::npos) << "no carriage returns in a log";
  fs::remove_all(out);
}

TEST(Cli, KilledRunLeavesEverySnapshotReadable) {
  const fs::path out = scratch("bedshear_cli_killed");
  fs::remove_all(out);
  const fs::path p = write_scene("long.toml", scene(out.string(), "", 1e-6, 10.0));
  Background long_run(p);
  ASSERT_TRUE(long_run.started());
  // Kill it at several moments while it writes snapshots every 100 steps.
  for (int i = 0; i < 40 && bedshear::list_snapshots(out.string()).size() < 8; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  long_run.stop();
  const auto files = bedshear::list_snapshots(out.string());
  ASSERT_GE(files.size(), 2u);
  for (const auto& f : files) EXPECT_NO_THROW(bedshear::read_snapshot(f)) << f;
  fs::remove_all(out);
}

TEST(Cli, InfoListsEveryEffectWithUnitsAndDefaults) {
  const Result r = run("info");
  EXPECT_EQ(r.status, 0);
  for (const char* s : {"[effects.gravity]", "[effects.contacts]", "[effects.walls]", "[run]",
                        "[domain]", "m/s^2", "default"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(Cli, InfoTakesASectionAsTheListingNamesIt) {
  // "[effects.drag]", "probes.flow_rate" and "[[grains]]" are how `info` heads its sections.
  for (const char* name : {"drag", "effects.drag", "[effects.drag]", "probes.flow_rate",
                           "flow_rate", "[[grains]]", "grains", "[run]"}) {
    const Result r = run(std::string("info '") + name + "'");
    EXPECT_EQ(r.status, 0) << name << ": " << r.out;
  }
  // A probe is not an effect, and the other way round.
  const Result r = run("info effects.flow_rate");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("no such effect or section"), std::string::npos) << r.out;
}
