// Damaged or crafted HDF5 files never corrupt memory: the readers check every rank and extent
// against the dataset it must match and name the file and the dataset in their error.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "common/Error.hpp"
#include "effects/Registry.hpp"
#include "io/Checkpoint.hpp"
#include "io/RunOutput.hpp"
#include "io/Snapshot.hpp"
#include "scene/Build.hpp"
#include "scene/Fingerprint.hpp"
#include "scene/SceneReader.hpp"
#include "tests/Messages.hpp"
#include "tests/Scratch.hpp"
#include "tests/TwoGrains.hpp"
#include "tests/io/H5Edit.hpp"

using namespace bedshear;
using test::has;
using test::replace_dataset;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  return test::scratch_path("bedshear_damaged") / name;
}

// A complete run's folder, written once for all tests of this file.
const fs::path& good_run() {
  static const fs::path dir = [] {
    const fs::path d = scratch("run");
    fs::remove_all(d);
    Scene scene = parse_scene(test::kTwoGrains, "scene.toml", builtin_effects());
    scene.output.folder = d.string();
    auto sim = test::build_scene(test::kTwoGrains);
    RunOutput out(scene.output, scene_record(scene), *sim);
    sim->run(scene.run.end_time, 1000, {&out});
    return d;
  }();
  return dir;
}

fs::path copy_of(const fs::path& from, const std::string& name) {
  const fs::path to = scratch(name);
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  return to;
}

// The extents of dataset `name` in `file`.
std::vector<hsize_t> dims_of(const fs::path& file, const std::string& name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t set = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  std::vector<hsize_t> dims(
      static_cast<std::size_t>(std::max(0, H5Sget_simple_extent_ndims(space))));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  H5Dclose(set);
  H5Fclose(f);
  return dims;
}

// The IoError's message of reading `file` as a snapshot, or "" when it reads.
std::string snapshot_error(const fs::path& file) {
  return test::message_of<IoError>([&] { read_snapshot(file.string()); });
}

// The InputError's message of restarting the two-grain scene (or `text`) from `file`.
std::string restart_error(const fs::path& file, const std::string& text = test::kTwoGrains) {
  return test::message_of([&] {
    auto sim = test::build_scene(text);
    read_checkpoint(file.string(), scene_record(parse_scene(text, "scene.toml", builtin_effects())),
                    *sim);
  });
}

}  // namespace

TEST(DamagedFiles, GoodFilesRead) {
  const auto files = list_snapshots(good_run().string());
  ASSERT_GE(files.size(), 2u);
  EXPECT_EQ(snapshot_error(files.back()), "");
  EXPECT_EQ(restart_error(good_run() / "checkpoint.h5"), "");
}

TEST(DamagedFiles, SnapshotOfWrongRankOrExtentIsNamed) {
  const fs::path snap = list_snapshots(good_run().string()).back();
  struct Case {
    std::string dataset;
    std::vector<hsize_t> dims;
    std::string expected;
  };
  for (const Case& c : std::vector<Case>{
           {"box/lo", {1, 1, 1, 1, 1, 1, 1, 3}, "dataset box/lo has 8 dimensions, expected 1"},
           {"grains/radius", {2, 5000, 1}, "dataset grains/radius has 3 dimensions, expected 1"},
           {"grains/radius", {5000}, "dataset grains/radius has 5000 rows, grains/id has 2"},
           {"grains/position", {1, 3}, "dataset grains/position has 1 rows, grains/id has 2"},
           {"grains/position", {2, 5}, "dataset grains/position is shaped (2, 5), expected (N, 3)"},
           {"grains/velocity", {2, 3, 1}, "dataset grains/velocity has 3 dimensions"},
           {"grains/species", {2}, ""},  // species 0 of one: still a valid file
       }) {
    SCOPED_TRACE(c.dataset);
    const fs::path bad = copy_of(snap, "bad.h5");
    replace_dataset(bad, c.dataset, c.dims, 0.0);
    const std::string m = snapshot_error(bad);
    if (c.expected.empty()) {
      EXPECT_EQ(m, "");
      continue;
    }
    EXPECT_TRUE(has(m, c.expected)) << m;
    EXPECT_TRUE(has(m, bad.string())) << m;
  }
}

TEST(DamagedFiles, SnapshotValuesAreChecked) {
  const fs::path snap = list_snapshots(good_run().string()).back();
  const fs::path nan_pos = copy_of(snap, "nan.h5");
  replace_dataset(nan_pos, "grains/position", {2, 3}, std::nan(""));
  EXPECT_TRUE(has(snapshot_error(nan_pos), "dataset grains/position row 0 is not finite"));
  const fs::path species = copy_of(snap, "species.h5");
  replace_dataset(species, "grains/species", {2}, 7.0);
  EXPECT_TRUE(has(snapshot_error(species), "grains/species row 0 is 7, the file names 1 species"));
  const fs::path radius = copy_of(snap, "radius.h5");
  replace_dataset(radius, "grains/radius", {2}, -1.0);
  EXPECT_TRUE(has(snapshot_error(radius), "grains/radius row 0 is -1"));
}

TEST(DamagedFiles, ArrayAttributeIsRefusedNotReadIntoOneValue) {
  const fs::path bad = copy_of(list_snapshots(good_run().string()).back(), "attr.h5");
  const hid_t f = H5Fopen(bad.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Adelete(f, "time");
  const hsize_t n = 1000;
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t a = H5Acreate2(f, "time", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  const std::vector<double> v(n, 1.0);
  H5Awrite(a, H5T_NATIVE_DOUBLE, v.data());
  H5Aclose(a);
  H5Sclose(space);
  H5Fclose(f);
  EXPECT_TRUE(has(snapshot_error(bad), "attribute /@time holds more than one value"));
}

TEST(DamagedFiles, CheckpointArraysAreCheckedAgainstTheIds) {
  const fs::path cp = good_run() / "checkpoint.h5";
  struct Case {
    std::string dataset;
    std::vector<hsize_t> dims;
    double fill;
    std::string expected;
  };
  for (const Case& c : std::vector<Case>{
           {"grains/position", {1, 3}, 0.005, "dataset grains/position has 1 rows for 2 grains"},
           {"grains/position", {2, 3}, std::nan(""), "dataset grains/position row 0 is not finite"},
           {"grains/radius", {2, 5000, 1}, 1e-3, "dataset grains/radius has 3 dimensions"},
           {"grains/mass", {2}, 0.0, "dataset grains/mass row 0 is 0"},
           {"clock/time", {1}, std::nan(""), "clock/time = nan s does not match clock/step"},
           {"clock/time", {1}, 1e-3, "clock/time = 0.001 s does not match clock/step"},
           {"grains/species", {2}, 3.0, "dataset grains/species row 0 is 3"},
           {"effects/contacts/contacts/list_nbr",
            {1},
            7.0,
            "the saved neighbour list is inconsistent"},
           {"effects/contacts/contacts/xi",
            {9},
            0.0,
            "the saved contact history differs in length"},
           {"effects/walls/walls/fn", {3}, 0.0, "the saved contact history differs in length"},
       }) {
    SCOPED_TRACE(c.dataset);
    const fs::path bad = copy_of(cp, "checkpoint.h5");
    replace_dataset(bad, c.dataset, c.dims, c.fill);
    const std::string m = restart_error(bad);
    EXPECT_TRUE(has(m, c.expected)) << m;
    EXPECT_TRUE(has(m, bad.string())) << m;
  }
}

TEST(DamagedFiles, NonFiniteEffectStateAndRecordedForcesAreRefused) {
  // Of the right extent, so that only the values are wrong: a run writes finite state only.
  const fs::path cp = good_run() / "checkpoint.h5";
  for (const std::string& name :
       {std::string("effects/contacts/contacts/xi"), std::string("effects/walls/walls/fn"),
        std::string("recorded_forces/force_contact_grains")}) {
    SCOPED_TRACE(name);
    const fs::path bad = copy_of(cp, "checkpoint.h5");
    const std::vector<hsize_t> dims = dims_of(bad, name);
    ASSERT_FALSE(dims.empty());
    replace_dataset(bad, name, dims, std::nan(""));
    const std::string m = restart_error(bad);
    EXPECT_TRUE(has(m, "dataset " + name + (name.starts_with("recorded") ? " row 0" : " entry 0") +
                           " is not finite"))
        << m;
    EXPECT_TRUE(has(m, bad.string())) << m;
  }
}

TEST(DamagedFiles, CheckpointWithGroupsNestedWithoutEndIsRefused) {
  // The manifest check lists every dataset: to a bounded depth, not by recursion.
  const fs::path bad = copy_of(good_run() / "checkpoint.h5", "checkpoint.h5");
  std::string deep = "extra";
  for (int i = 0; i < 40; ++i) deep += "/g";
  const hid_t f = H5Fopen(bad.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  H5Gclose(H5Gcreate2(f, deep.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT));
  H5Pclose(lcpl);
  H5Fclose(f);
  const std::string m = restart_error(bad);
  EXPECT_TRUE(has(m, "groups below / nest deeper than 32")) << m;
  EXPECT_TRUE(has(m, bad.string())) << m;
}

TEST(DamagedFiles, CheckpointOfAnotherSceneNamesTheDifference) {
  const fs::path cp = good_run() / "checkpoint.h5";
  std::string other = test::kTwoGrains;
  other.replace(other.find("name = \"glass\""), 14, "name = \"glass\"\nyoungs_modulus = 5e9");
  const std::string m = restart_error(cp, other);
  EXPECT_TRUE(has(m,
                  "[[materials]] #1 youngs_modulus: the checkpoint's scene has 460000000, "
                  "this one 5000000000"))
      << m;
  // What may change on restart does not count.
  std::string later = test::kTwoGrains;
  later.replace(later.find("end_time = 2e-4"), 15, "end_time = 1e-3\nmax_steps = 5");
  EXPECT_EQ(restart_error(cp, later + "[output]\nsnapshot_interval = 1e-5\n"), "");
}
