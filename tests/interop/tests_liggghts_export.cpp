// export-liggghts: the deck and data file of a DEM-only scene, and the refusal of what does
// not map (each naming the effect or key, exit status 2 at the command line).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "interop/LiggghtsDeck.hpp"
#include "scene/Build.hpp"
#include "scene/SceneReader.hpp"
#include "tests/Messages.hpp"

namespace bedshear {
namespace {

namespace fs = std::filesystem;
using test::has;
using test::message_of;
const std::string kData = BEDSHEAR_INTEROP_DATA;

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string small_bed() {
  return text_of(kData + "/small_bed.toml");
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

TEST(LiggghtsExport, DeckOfTheSmallBed) {
  const fs::path dir = fs::temp_directory_path() / "bedshear_export_small_bed";
  fs::remove_all(dir);
  const EffectRegistry reg = builtin_effects();
  const Scene scene = parse_scene(small_bed(), "small_bed.toml", reg);
  const LiggghtsDeck d = export_liggghts(scene, reg, dir.string());
  EXPECT_EQ(d.grains, 20u);
  EXPECT_EQ(d.steps, 250000);
  EXPECT_EQ(d.dump_every, 250000);  // snapshot_interval 0: first and last
  const std::string deck = text_of(dir / d.deck);
  for (const char* line :
       {"boundary p p f\n",
        "fix m1 all property/global youngsModulus peratomtype 460000000 460000000 460000000\n",
        "pair_style gran model hertz tangential history rolling_friction cdt\n",
        "coefficientRollingFriction peratomtypepair 3 0.05 0.05 0.05",
        "fix m3 all property/global coefficientRestitution peratomtypepair 3 0.051 0.051 0.051",
        "fix m4 all property/global coefficientFriction peratomtypepair 3 0.6 0.6 0.6",
        "timestep 1e-06\n", "fix gravity all gravity 9.81 vector 0 0 -1\n",
        "fix floor all wall/gran model hertz tangential history rolling_friction cdt primitive "
        "type 3 zplane 0\n",
        "fix lid all wall/gran model hertz tangential history rolling_friction cdt primitive type "
        "3 zplane 0.02\n",
        "neighbor 0.0002 bin\n", "run 250000\n"})
    EXPECT_TRUE(has(deck, line)) << line << "\n" << deck;
  EXPECT_FALSE(has(deck, "xplane"));  // periodic x and y: no walls there

  // The data file holds the scene's grains exactly (17 digits), LIGGGHTS ids = bedshear's + 1.
  std::vector<std::string> warnings;
  const auto sim = build_simulation(scene, reg, warnings);
  const GrainSet& g = sim->system().grains;
  std::istringstream data(text_of(dir / d.data));
  std::string line;
  while (std::getline(data, line) && line != "Atoms") {
  }
  std::getline(data, line);
  for (std::size_t n = 0; n < g.size(); ++n) {
    long long id = 0;
    int type = 0;
    double diameter = 0, density = 0;
    Vec3 x;
    data >> id >> type >> diameter >> density >> x.x >> x.y >> x.z;
    std::size_t i = 0;
    while (g.id[i] != id - 1) ++i;
    EXPECT_EQ(type, g.species[i] + 1);
    EXPECT_EQ(diameter, 2 * g.radius[i]);
    EXPECT_EQ(density, 2500.0);
    EXPECT_EQ(x.x, g.position[i].x);
    EXPECT_EQ(x.z, g.position[i].z);
  }
  fs::remove_all(dir);
}

TEST(LiggghtsExport, WithoutRollingFrictionAndWithAConstantLid) {
  const EffectRegistry reg = builtin_effects();
  std::string s = replaced(small_bed(), "rolling_friction = 0.05\n", "");
  s = replaced(s, "lid = false", "lid = true\nlid_velocity = [[0.0, 0.1]]");
  const fs::path dir = fs::temp_directory_path() / "bedshear_export_lid";
  const LiggghtsDeck d = export_liggghts(parse_scene(s, "lid.toml", reg), reg, dir.string());
  const std::string deck = text_of(dir / d.deck);
  EXPECT_TRUE(has(deck, "pair_style gran model hertz tangential history\n"));
  EXPECT_FALSE(has(deck, "rolling_friction"));
  EXPECT_TRUE(has(deck, "primitive type 3 zplane 0.02 shear x 0.1\n")) << deck;
  fs::remove_all(dir);
}

TEST(LiggghtsExport, WhatDoesNotMapIsRefusedNamingIt) {
  const EffectRegistry reg = builtin_effects();
  auto refusal = [&](const std::string& text) {
    return message_of([&] { check_liggghts_mappable(parse_scene(text, "s.toml", reg), reg); });
  };
  const std::string bed = small_bed();
  EXPECT_TRUE(has(refusal(bed + "[effects.fluid]\ncells = [4, 4, 8]\n"), "[effects.fluid]"));
  EXPECT_TRUE(has(refusal(bed + "[probes.energy]\n"), "[probes.energy]"));
  EXPECT_TRUE(
      has(refusal(replaced(bed, "[effects.contacts]", "[effects.contacts]\ntensile = \"clipped\"")),
          "[effects.contacts] key 'tensile'"));
  EXPECT_TRUE(
      has(refusal(replaced(bed, "[effects.walls]", "[effects.walls]\nconvention = \"rigid\"")),
          "[effects.walls] key 'convention'"));
  EXPECT_TRUE(has(
      refusal(replaced(bed, "lid = false", "lid = true\nlid_velocity = [[0.0, 0.0], [0.1, 0.05]]")),
      "[domain] key 'lid_velocity'"));
  EXPECT_TRUE(has(refusal(replaced(bed, "[effects.contacts]\n", "")), "[effects.contacts]"));
  EXPECT_EQ(refusal(bed), "");
}

TEST(LiggghtsExport, PeriodicSidesShorterThanTwiceTheContactRangeAreRefused) {
  // 4.5 mm against grains up to 3.2 mm and a 0.2 mm skin: a grain between two images of one
  // neighbour (LIGGGHTS then reports contact forces that do not balance its weight).
  const EffectRegistry reg = builtin_effects();
  std::string s =
      replaced(small_bed(), "size = [0.007, 0.007, 0.02]", "size = [0.007, 0.0045, 0.02]");
  for (int batch = 0; batch < 2; ++batch)
    s = replaced(s, "region_hi = [0.007, 0.007,", "region_hi = [0.007, 0.0045,");
  const fs::path dir = fs::temp_directory_path() / "bedshear_export_narrow";
  fs::remove_all(dir);
  const std::string m =
      message_of([&] { export_liggghts(parse_scene(s, "narrow.toml", reg), reg, dir.string()); });
  EXPECT_TRUE(has(m, "[domain] key 'size'") && has(m, "periodic side y")) << m;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(LiggghtsExport, CommandLineRefusalExitsTwoAndWritesNothing) {
  const fs::path dir = fs::temp_directory_path() / "bedshear_export_cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "wet.toml") << small_bed() << "[effects.fluid]\ncells = [4, 4, 8]\n";
  const std::string log = (dir / "log.txt").string();
  const std::string cmd = std::string(BEDSHEAR_BINARY) + " export-liggghts " +
                          (dir / "wet.toml").string() + " --out " + (dir / "deck").string() +
                          " > " + log + " 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  const std::string out = text_of(log);
  EXPECT_TRUE(has(out, "[effects.fluid]") && has(out, "remedy")) << out;
  EXPECT_FALSE(fs::exists(dir / "deck"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace bedshear
