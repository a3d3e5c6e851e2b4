// Bad input gets one clear message naming the file, line or key, and the remedy.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/Error.hpp"
#include "effects/Registry.hpp"
#include "scene/Build.hpp"
#include "scene/SceneReader.hpp"
#include "tests/Messages.hpp"

using namespace bedshear;

namespace {

const std::string kGood = R"(
[domain]
size = [0.01, 0.01, 0.02]

[[materials]]
name = "glass"
restitution = 0.5

[[grains]]
species = "large"
material = "glass"
positions = [[0.005, 0.005, 0.01]]
diameters = [3e-3]

[effects.gravity]

[run]
dt = 1e-5
end_time = 0.01
)";

// The InputError's message for `text`, or "" when it parses.
std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "scene.toml", builtin_effects());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST(SceneErrors, GoodSceneParses) {
  EXPECT_EQ(error_of(kGood), "");
  const Scene s = parse_scene(kGood, "scene.toml", builtin_effects());
  EXPECT_DOUBLE_EQ(s.materials.at(0).restitution, 0.5);
  EXPECT_DOUBLE_EQ(s.materials.at(0).friction, 0.6);  // default from the schema
  EXPECT_EQ(s.effects.size(), 1u);
}

TEST(SceneErrors, MalformedFileNamesTheLine) {
  const std::string m = error_of(replaced(kGood, "restitution = 0.5", "restitution = = 0.5"));
  EXPECT_NE(m.find("scene.toml:7"), std::string::npos) << m;
  EXPECT_NE(m.find("malformed TOML"), std::string::npos) << m;
  EXPECT_NE(m.find("remedy"), std::string::npos) << m;
}

TEST(SceneErrors, UnknownKeySuggestsTheClosest) {
  const std::string m = error_of(replaced(kGood, "restitution = 0.5", "restitusion = 0.5"));
  EXPECT_NE(m.find("scene.toml:7"), std::string::npos) << m;
  EXPECT_NE(m.find("restitusion"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'restitution'"), std::string::npos) << m;
}

TEST(SceneErrors, UnknownEffectSuggestsTheClosest) {
  const std::string m = error_of(replaced(kGood, "[effects.gravity]", "[effects.gravty]"));
  EXPECT_NE(m.find("[effects.gravty]"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown effect"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'gravity'"), std::string::npos) << m;
}

TEST(SceneErrors, WrongTypeNamesKeyAndExpectedForm) {
  const std::string m = error_of(replaced(kGood, "restitution = 0.5", "restitution = \"high\""));
  EXPECT_NE(m.find("key 'restitution'"), std::string::npos) << m;
  EXPECT_NE(m.find("expected a number, got a string"), std::string::npos) << m;
}

TEST(SceneErrors, RestitutionAboveOneIsOutOfBounds) {
  const std::string m = error_of(replaced(kGood, "restitution = 0.5", "restitution = 1.2"));
  EXPECT_NE(m.find("scene.toml:7"), std::string::npos) << m;
  EXPECT_NE(m.find("out of bounds (0, 1]"), std::string::npos) << m;
  EXPECT_NE(m.find("remedy: choose a value in (0, 1]"), std::string::npos) << m;
}

TEST(SceneErrors, MissingRequiredKeyIsNamed) {
  const std::string m = error_of(replaced(kGood, "end_time = 0.01", ""));
  EXPECT_NE(m.find("[run]"), std::string::npos) << m;
  EXPECT_NE(m.find("required key 'end_time'"), std::string::npos) << m;
}

TEST(SceneErrors, UnknownMaterialIsNamed) {
  const std::string m = error_of(replaced(kGood, "material = \"glass\"", "material = \"glas\""));
  EXPECT_NE(m.find("no material 'glas'"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'glass'"), std::string::npos) << m;
}

TEST(SceneErrors, GrainOutsideTheBoxIsRefused) {
  const std::string m =
      error_of(replaced(kGood, "[[0.005, 0.005, 0.01]]", "[[0.005, 0.005, 0.05]]"));
  EXPECT_NE(m.find("outside the box"), std::string::npos) << m;
}

TEST(SceneErrors, MissingFileIsNamed) {
  try {
    read_scene("no/such/scene.toml", builtin_effects());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/scene.toml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(SceneErrors, FolderGivenAsTheSceneIsNamed) {
  // A folder opens as an empty stream: it must not read as a scene without keys.
  const std::string folder = std::filesystem::temp_directory_path().string();
  const std::string m = test::message_of([&] { read_scene(folder, builtin_effects()); });
  EXPECT_NE(m.find("is a folder, not a scene file"), std::string::npos) << m;
}

TEST(SceneErrors, SceneWithoutEffectsIsRefused) {
  const std::string m = error_of(replaced(kGood, "[effects.gravity]", ""));
  EXPECT_NE(m.find("names no effects"), std::string::npos) << m;
}

TEST(SceneErrors, NegativeViscosityIsOutOfBounds) {
  const std::string m = error_of(replaced(
      kGood, "[effects.gravity]", "[effects.gravity]\n[effects.fluid]\nviscosity = -0.651"));
  EXPECT_NE(m.find("[effects.fluid] key 'viscosity'"), std::string::npos) << m;
  EXPECT_NE(m.find("out of bounds > 0"), std::string::npos) << m;
}

TEST(SceneErrors, CouplingWithoutFluidNamesTheMissingEffect) {
  const std::string m =
      error_of(replaced(kGood, "[effects.gravity]", "[effects.gravity]\n[effects.drag]"));
  EXPECT_NE(m.find("[effects.drag]"), std::string::npos) << m;
  EXPECT_NE(m.find("needs effect 'fluid'"), std::string::npos) << m;
}
