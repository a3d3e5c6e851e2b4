// Runs as a user starts them: one run per output folder, command-line values checked, a
// restarted run writing exactly what the straight run writes, a full disk ending in a message
// with every file written before it intact.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <thread>

#include "io/Hdf5.hpp"
#include "io/Snapshot.hpp"
#include "tests/Messages.hpp"
#include "tests/SameBits.hpp"
#include "tests/app/Cli.hpp"

using namespace bedshear::test;

namespace {

// Two grains settling through a liquid with drag, snapshots every 1e-4 s.
std::string fluid_scene(const std::string& out, double end) {
  std::string s = scene(out, "", 1e-6, end);
  const std::string fluid =
      "[effects.fluid]\ncells = [4, 4, 8]\n[effects.void_fraction]\n[effects.drag]\n[run]";
  return s.replace(s.find("[run]"), 5, fluid);
}

std::vector<double> series(const fs::path& folder, const std::string& name) {
  return bedshear::h5::File::open((folder / "timeseries.h5").string())
      .read_real("timeseries/" + name);
}

}  // namespace

TEST(CliRuns, RestartedRunWritesWhatTheStraightRunWrites) {
  const fs::path a = scratch("bedshear_cli_straight"), b = scratch("bedshear_cli_restarted");
  fs::remove_all(a);
  fs::remove_all(b);
  const Result ra =
      run("run " + write_scene("a.toml", fluid_scene(a.string(), 4e-4)).string() + " --quiet");
  ASSERT_EQ(ra.status, 0) << ra.out;
  const fs::path sb = write_scene("b.toml", fluid_scene(b.string(), 4e-4));
  const Result half = run("run " + sb.string() + " --quiet --end-time 2e-4");
  ASSERT_EQ(half.status, 0) << half.out;
  const Result rest =
      run("run " + sb.string() + " --quiet --restart " + (b / "checkpoint.h5").string());
  ASSERT_EQ(rest.status, 0) << rest.out;

  const auto fa = bedshear::list_snapshots(a.string()), fb = bedshear::list_snapshots(b.string());
  ASSERT_EQ(fa.size(), 5u);  // t = 0, 1, 2, 3, 4 x 1e-4 s
  ASSERT_EQ(fb.size(), fa.size());
  for (std::size_t k = 0; k < fa.size(); ++k) {
    const auto sa = bedshear::read_snapshot(fa[k]), sb2 = bedshear::read_snapshot(fb[k]);
    EXPECT_EQ(sa.time, sb2.time) << k;
    ASSERT_EQ(sa.grains.position.size(), sb2.grains.position.size());
    EXPECT_TRUE(same_bits(sa.grains.position, sb2.grains.position)) << "snapshot " << k;
    EXPECT_TRUE(same_bits(sa.grains.velocity, sb2.grains.velocity)) << "snapshot " << k;
  }
  // The same index (the paths are relative) and the same time series, row for row.
  EXPECT_EQ(text_of(a / "run.xmf"), text_of(b / "run.xmf"));
  for (const char* col : {"time", "step", "grains/kinetic_energy", "drag/force_z"}) {
    const auto x = series(a, col), y = series(b, col);
    ASSERT_EQ(x.size(), y.size()) << col;
    EXPECT_TRUE(same_bits(x, y)) << col;
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(CliRuns, KilledAndRestartedRunWritesWhatTheStraightRunWrites) {
  // Killed at whatever moment after its first periodic checkpoint, then restarted from it.
  const fs::path a = scratch("bedshear_cli_whole"), b = scratch("bedshear_cli_killed_restarted");
  fs::remove_all(a);
  fs::remove_all(b);
  auto with_checkpoints = [](const fs::path& out) {
    return fluid_scene(out.string(), 3e-3) + "checkpoint_interval = 5e-4\n";
  };
  ASSERT_EQ(
      run("run " + write_scene("whole.toml", with_checkpoints(a)).string() + " --quiet").status, 0);
  const fs::path sb = write_scene("killed.toml", with_checkpoints(b));
  {
    Background first(sb);
    ASSERT_TRUE(first.started());
    for (int i = 0; i < 2000 && !fs::exists(b / "checkpoint.h5"); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(fs::exists(b / "checkpoint.h5"));
  const Result rest =
      run("run " + sb.string() + " --quiet --restart " + (b / "checkpoint.h5").string());
  ASSERT_EQ(rest.status, 0) << rest.out;
  const auto fa = bedshear::list_snapshots(a.string()), fb = bedshear::list_snapshots(b.string());
  ASSERT_EQ(fa.size(), fb.size());
  const auto sa = bedshear::read_snapshot(fa.back()), sb2 = bedshear::read_snapshot(fb.back());
  ASSERT_EQ(sa.grains.position.size(), sb2.grains.position.size());
  EXPECT_TRUE(same_bits(sa.grains.position, sb2.grains.position));
  EXPECT_EQ(text_of(a / "run.xmf"), text_of(b / "run.xmf"));
  const auto x = series(a, "grains/kinetic_energy"), y = series(b, "grains/kinetic_energy");
  ASSERT_EQ(x.size(), y.size());
  EXPECT_TRUE(same_bits(x, y));
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(CliRuns, SecondRunIntoAFolderIsRefusedUnlessOverwritten) {
  const fs::path out = scratch("bedshear_cli_twice");
  fs::remove_all(out);
  const fs::path p = write_scene("twice.toml", scene(out.string()));
  ASSERT_EQ(run("run " + p.string() + " --quiet").status, 0);
  const auto first = bedshear::list_snapshots(out.string());
  const Result again = run("run " + p.string() + " --quiet");
  EXPECT_EQ(again.status, 2) << again.out;
  EXPECT_TRUE(has(again.out, "holds the output of another run")) << again.out;
  EXPECT_TRUE(has(again.out, "--overwrite")) << again.out;
  const Result over = run("run " + p.string() + " --quiet --overwrite");
  EXPECT_EQ(over.status, 0) << over.out;
  EXPECT_EQ(bedshear::list_snapshots(out.string()), first);
  const std::string xmf = text_of(out / "run.xmf");
  EXPECT_EQ(xmf.find("<Time Value=\"0\"/>"), xmf.rfind("<Time Value=\"0\"/>")) << "t = 0 once";
  fs::remove_all(out);
}

TEST(CliRuns, FolderThatIsNoFolderOfItsOwnIsRefused) {
  for (const std::string folder : {"", "/"}) {
    const Result r = run("run " + write_scene("root.toml", scene(folder)).string() + " --quiet");
    EXPECT_EQ(r.status, 2) << folder << ": " << r.out;
    EXPECT_TRUE(has(r.out, "key 'folder'")) << r.out;
    EXPECT_TRUE(has(r.out, "is not a folder a run may write into")) << r.out;
  }
}

TEST(CliRuns, TwoRunsAtOnceIntoOneFolderAreRefused) {
  const fs::path out = scratch("bedshear_cli_locked");
  fs::remove_all(out);
  const fs::path p = write_scene("locked.toml", scene(out.string(), "", 1e-6, 10.0));
  Background first(p);
  ASSERT_TRUE(first.started());
  for (int i = 0; i < 100 && bedshear::list_snapshots(out.string()).empty(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const Result second = run("run " + p.string() + " --quiet --overwrite");
  first.stop();
  EXPECT_EQ(second.status, 2) << second.out;
  EXPECT_TRUE(has(second.out, "another run is writing into")) << second.out;
  // The lock goes with the killed process: the folder can be taken over now.
  EXPECT_EQ(
      run("run " + write_scene("short.toml", scene(out.string())).string() + " --quiet --overwrite")
          .status,
      0);
  fs::remove_all(out);
}

TEST(CliRuns, EndTimeOptionIsChecked) {
  const fs::path out = scratch("bedshear_cli_end_time");
  fs::remove_all(out);
  const fs::path p = write_scene("end.toml", scene(out.string()));
  for (const char* v : {"nan", "-1", "0", "inf"}) {
    const Result r = run("run " + p.string() + " --quiet --end-time " + v);
    EXPECT_EQ(r.status, 2) << v << ": " << r.out;
    EXPECT_TRUE(has(r.out, "--end-time")) << r.out;
    EXPECT_FALSE(fs::exists(out)) << v << ": nothing is written for bad input";
  }
}

TEST(CliRuns, StepLongerThanTheRunIsRefused) {
  // A fluid step of 10^6 DEM steps of 1e-6 s = 1 s for a run of 1e-3 s.
  std::string s = scene(scratch("bedshear_cli_long_step").string(), "", 1e-6, 1e-3);
  s.replace(s.find("coupling_interval = 10"), 22, "coupling_interval = 1000000");
  const Result r = run("run " + write_scene("step.toml", s).string() + " --quiet");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, "[run] key 'coupling_interval'")) << r.out;
  EXPECT_TRUE(has(r.out, "= 1 s is longer than the run (end_time = 0.001 s)")) << r.out;
}

TEST(CliRuns, BoxTooSmallForTheGrainsIsRefusedBeforeAnyFile) {
  const fs::path out = scratch("bedshear_cli_small_box");
  fs::remove_all(out);
  std::string s = scene(out.string());
  // 3 mm grains need a periodic side of at least 2 x (3 mm + skin).
  s.replace(s.find("size = [0.01, 0.01, 0.02]"), 25, "size = [0.005, 0.01, 0.02]");
  s.replace(s.find("[0.005, 0.005, 0.0016], [0.005, 0.005, 0.0047]"), 46,
            "[0.0025, 0.005, 0.0016], [0.0025, 0.005, 0.0047]");
  const Result r = run("run " + write_scene("small.toml", s).string() + " --quiet");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, "[domain] key 'size'")) << r.out;
  EXPECT_TRUE(has(r.out, "the periodic side x = 0.005 m")) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

// Every file the run left in `out` reads back whole.
void expect_whole_files(const fs::path& out) {
  for (const auto& f : bedshear::list_snapshots(out.string()))
    EXPECT_NO_THROW(bedshear::read_snapshot(f)) << f;
  if (fs::exists(out / "timeseries.h5")) {
    EXPECT_NO_THROW(series(out, "time"));
  }
  if (fs::exists(out / "checkpoint.h5")) {
    EXPECT_NO_THROW(bedshear::h5::File::open((out / "checkpoint.h5").string()));
  }
  if (fs::exists(out / "run.xmf")) {
    EXPECT_TRUE(text_of(out / "run.xmf").ends_with("</Xdmf>\n"));
  }
}

TEST(CliRuns, FullDiskEndsWithAMessageAndEveryFileWrittenBeforeIsWhole) {
  // /dev/full fails every write with ENOSPC: a temporary name linked to it is a full disk for
  // that one file, on any Linux machine, without mounting anything.
  for (const std::string full : {"snapshots/000002.h5.partial", "run.xmf.partial",
                                 "timeseries.h5.partial", "checkpoint.h5.partial"}) {
    SCOPED_TRACE(full);
    const fs::path out = scratch("bedshear_cli_full");
    fs::remove_all(out);
    fs::create_directories(out / "snapshots");
    fs::create_symlink("/dev/full", out / full);
    const Result r =
        run("run " + write_scene("full.toml", scene(out.string())).string() + " --quiet");
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_TRUE(has(r.out, "the disk is full")) << r.out;
    expect_whole_files(out);
    fs::remove_all(out);
  }
}

TEST(CliRuns, RestartErrorsExitTwoAndCreateNothing) {
  const fs::path done = scratch("bedshear_cli_done"), fresh = scratch("bedshear_cli_fresh");
  fs::remove_all(done);
  fs::remove_all(fresh);
  const fs::path p = write_scene("done.toml", scene(done.string()));
  ASSERT_EQ(run("run " + p.string() + " --quiet").status, 0);
  const std::string cp = (done / "checkpoint.h5").string();
  // Other materials: refused, the key named.
  const fs::path other = write_scene("other.toml", scene(done.string(), "friction = 0.3"));
  const Result r1 =
      run("run " + other.string() + " --quiet --output " + fresh.string() + " --restart " + cp);
  EXPECT_EQ(r1.status, 2) << r1.out;
  EXPECT_TRUE(has(r1.out, "[[materials]] #1 friction")) << r1.out;
  // A clock past the end.
  const Result r2 = run("run " + p.string() + " --quiet --output " + fresh.string() +
                        " --end-time 1e-4 --restart " + cp);
  EXPECT_EQ(r2.status, 2) << r2.out;
  EXPECT_TRUE(has(r2.out, "past end_time = 0.0001 s")) << r2.out;
  // A file that is no checkpoint.
  const Result r3 =
      run("run " + p.string() + " --quiet --output " + fresh.string() + " --restart " + p.string());
  EXPECT_EQ(r3.status, 2) << r3.out;
  EXPECT_FALSE(fs::exists(fresh));
  fs::remove_all(done);
}

TEST(CliRuns, DamagedSnapshotIsAnInputErrorForRender) {
  const fs::path out = scratch("bedshear_cli_render_damaged");
  fs::remove_all(out);
  ASSERT_EQ(run("run " + write_scene("r.toml", scene(out.string())).string() + " --quiet").status,
            0);
  const std::string snap = bedshear::list_snapshots(out.string()).back();
  // The same file cut short: HDF5 cannot open it.
  fs::resize_file(snap, fs::file_size(snap) / 2);
  const Result r = run("render " + snap + " --out " + (out / "x.png").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(has(r.out, snap)) << r.out;
  fs::remove_all(out);
}

TEST(CliRuns, SmallTmpfsFillsUpWithAMessageAndWholeFiles) {
  // The same on a real 64 KiB file system, where the machine allows mounting one.
  const fs::path mnt = scratch("bedshear_cli_tmpfs");
  fs::create_directories(mnt);
  if (std::system(("mount -t tmpfs -o size=64k tmpfs " + mnt.string() + " 2>/dev/null").c_str()) !=
      0)
    GTEST_SKIP() << "cannot mount a tmpfs here";
  struct Unmount {
    fs::path at;
    ~Unmount() {
      if (std::system(("umount " + at.string()).c_str()) == 0) fs::remove(at);
    }
  } unmount{mnt};
  const fs::path out = mnt / "out";
  std::string s = scene(out.string(), "", 1e-6, 2e-3);
  s.replace(s.find("snapshot_interval = 1e-4"), 24, "snapshot_interval = 1e-5");
  const Result r = run("run " + write_scene("tmpfs.toml", s).string() + " --quiet");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_TRUE(has(r.out, "the disk is full")) << r.out;
  EXPECT_GE(bedshear::list_snapshots(out.string()).size(), 1u);
  expect_whole_files(out);
}
