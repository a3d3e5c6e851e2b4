// Only the effects a scene names are built: no fluid, no grid; one grain, no neighbour search.
#include <gtest/gtest.h>

#include <string>

#include "dem/Contacts.hpp"
#include "effects/Registry.hpp"
#include "scene/Build.hpp"
#include "scene/SceneReader.hpp"

using namespace bedshear;

namespace {

std::string scene_with(const std::string& grains, const std::string& effects) {
  return R"(
[domain]
size = [0.02, 0.02, 0.02]
[[materials]]
name = "glass"
[[grains]]
species = "s"
material = "glass"
)" + grains +
         "\n" + effects +
         R"(
[run]
dt = 1e-6
end_time = 1e-4
)";
}

std::unique_ptr<Simulation> build(const std::string& text) {
  std::vector<std::string> warnings;
  const auto reg = builtin_effects();
  return build_simulation(parse_scene(text, "scene.toml", reg), reg, warnings);
}

}  // namespace

TEST(OnlyNamedEffects, SceneWithoutFluidAllocatesNoGrid) {
  auto sim =
      build(scene_with("positions = [[0.01, 0.01, 0.005], [0.01, 0.01, 0.0081]]\n"
                       "diameters = [3e-3]",
                       "[effects.gravity]\n[effects.contacts]\n[effects.walls]"));
  for (int i = 0; i < 10; ++i) sim->step();
  EXPECT_EQ(sim->system().fluid, nullptr);
  EXPECT_EQ(sim->effects().size(), 3u);
}

TEST(OnlyNamedEffects, SingleGrainBuildsNoNeighbourSearch) {
  auto sim = build(scene_with("positions = [[0.01, 0.01, 0.005]]\ndiameters = [3e-3]",
                              "[effects.gravity]\n[effects.contacts]\n[effects.walls]"));
  for (int i = 0; i < 10; ++i) sim->step();
  const auto* contacts = dynamic_cast<const Contacts*>(sim->find("contacts"));
  ASSERT_NE(contacts, nullptr);
  EXPECT_FALSE(contacts->has_neighbour_search());
}

TEST(OnlyNamedEffects, TwoGrainsDoBuildTheNeighbourSearch) {
  auto sim =
      build(scene_with("positions = [[0.01, 0.01, 0.005], [0.01, 0.01, 0.012]]\n"
                       "diameters = [3e-3]",
                       "[effects.contacts]"));
  sim->step();
  const auto* contacts = dynamic_cast<const Contacts*>(sim->find("contacts"));
  ASSERT_NE(contacts, nullptr);
  EXPECT_TRUE(contacts->has_neighbour_search());
}

TEST(OnlyNamedEffects, EffectsNotNamedAreNotBuilt) {
  auto sim = build(
      scene_with("positions = [[0.01, 0.01, 0.005]]\ndiameters = [3e-3]", "[effects.gravity]"));
  EXPECT_EQ(sim->find("contacts"), nullptr);
  EXPECT_EQ(sim->find("walls"), nullptr);
  EXPECT_NE(sim->find("gravity"), nullptr);
}
