// Scene keys for how grains move: omegas (spin), fixed / fixed_each (held), prescribed
// (constant velocity), and a liquid-only scene without materials. Each against its exact motion.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/Error.hpp"
#include "effects/Registry.hpp"
#include "scene/Build.hpp"
#include "scene/SceneReader.hpp"

using namespace bedshear;

namespace {

const std::string kBox = R"(
[domain]
size = [0.02, 0.02, 0.02]
lid = false
[[materials]]
name = "glass"
)";

const std::string kRun = R"(
[run]
dt = 1e-6
coupling_interval = 10
end_time = 1e-2
)";

std::unique_ptr<Simulation> build(const std::string& text) {
  std::vector<std::string> warnings;
  const auto reg = builtin_effects();
  return build_simulation(parse_scene(text, "scene.toml", reg), reg, warnings);
}

void steps(Simulation& sim, int n) {
  for (int i = 0; i < n; ++i) sim.step();
}

}  // namespace

// Free flight under gravity: no torque, so I omega (about the centre) stays exactly as given,
// and the centre follows x0 + v0 t + g t^2 / 2 (velocity Verlet is exact for a constant force).
TEST(GrainMotion, SpinningGrainKeepsItsAngularMomentumInFreeFlight) {
  auto sim = build(kBox + R"(
[[grains]]
species = "s"
material = "glass"
positions = [[0.01, 0.01, 0.015]]
diameters = [2e-3]
velocities = [[0.1, 0.0, 0.0]]
omegas = [[30.0, -20.0, 500.0]]
[effects.gravity]
[effects.contacts]
[effects.walls]
)" + kRun);
  steps(*sim, 100);  // 1 ms
  const GrainSet& g = sim->system().grains;
  const double t = sim->system().clock.time;
  EXPECT_EQ(g.omega[0], (Vec3{30.0, -20.0, 500.0}));
  EXPECT_NEAR(g.position[0].x, 0.01 + 0.1 * t, 1e-15);
  EXPECT_NEAR(g.position[0].z, 0.015 - 0.5 * 9.81 * t * t, 1e-15);
}

// A held grain on the floor under gravity, hit by a falling grain: it stays where it was,
// at rest, while the other one bounces off it.
TEST(GrainMotion, FixedGrainDoesNotMoveUnderGravityAndContacts) {
  auto sim = build(kBox + R"(
[[grains]]
species = "bed"
material = "glass"
positions = [[0.01, 0.01, 0.0009]]
diameters = [2e-3]
fixed = true
[[grains]]
species = "falling"
material = "glass"
positions = [[0.01, 0.01, 0.00295]]
diameters = [2e-3]
velocities = [[0.0, 0.0, -0.5]]
[effects.gravity]
[effects.contacts]
[effects.walls]
)" + kRun);
  const Vec3 x0 = sim->system().grains.position[0];
  steps(*sim, 100);  // 1 ms: the falling grain (hits it after 0.1 ms) has bounced
  const GrainSet& g = sim->system().grains;
  EXPECT_EQ(g.position[0], x0);
  EXPECT_EQ(g.velocity[0], Vec3{});
  EXPECT_EQ(g.omega[0], Vec3{});
  EXPECT_GT(g.velocity[1].z, 0.0);  // it bounced
}

TEST(GrainMotion, FixedEachHoldsOnlyTheGrainsFlagged) {
  auto sim = build(kBox + R"(
[[grains]]
species = "s"
material = "glass"
positions = [[0.005, 0.01, 0.01], [0.015, 0.01, 0.01]]
diameters = [2e-3]
fixed_each = [1, 0]
[effects.gravity]
)" + kRun);
  steps(*sim, 100);
  const GrainSet& g = sim->system().grains;
  const double t = sim->system().clock.time;
  EXPECT_EQ(g.position[0], (Vec3{0.005, 0.01, 0.01}));
  EXPECT_NEAR(g.position[1].z, 0.01 - 0.5 * 9.81 * t * t, 1e-15);
}

// A prescribed grain keeps its velocity and spin under gravity and contacts with a wall of
// grains it passes through: x(t) = x0 + v t.
TEST(GrainMotion, PrescribedVelocityKeepsPositionLinearInTime) {
  auto sim = build(kBox + R"(
[[grains]]
species = "mover"
material = "glass"
positions = [[0.004, 0.01, 0.01]]
diameters = [2e-3]
velocities = [[0.5, 0.0, 0.1]]
omegas = [[0.0, 40.0, 0.0]]
prescribed = true
[[grains]]
species = "obstacle"
material = "glass"
positions = [[0.0062, 0.01, 0.0105]]
diameters = [2e-3]
fixed = true
[effects.gravity]
[effects.contacts]
[effects.walls]
)" + kRun);
  steps(*sim, 100);  // 1 ms: the mover overlaps the obstacle on its way
  const GrainSet& g = sim->system().grains;
  const double t = sim->system().clock.time;
  EXPECT_EQ(g.velocity[0], (Vec3{0.5, 0.0, 0.1}));
  EXPECT_EQ(g.omega[0], (Vec3{0.0, 40.0, 0.0}));
  EXPECT_NEAR(g.position[0].x, 0.004 + 0.5 * t, 1e-15);
  EXPECT_NEAR(g.position[0].z, 0.01 + 0.1 * t, 1e-15);
  EXPECT_NE(g.force[0].x, 0.0);  // it was pushed, and did not yield
}

TEST(GrainMotion, LiquidOnlySceneNeedsNoMaterials) {
  auto sim = build(R"(
[domain]
size = [0.02, 0.01, 0.01]
lid_velocity = [[0.0, 0.01]]
[effects.fluid]
cells = [4, 2, 8]
[run]
dt = 1e-4
end_time = 1e-3
)");
  steps(*sim, 5);
  ASSERT_NE(sim->system().fluid, nullptr);
  EXPECT_TRUE(sim->system().grains.empty());
}

namespace {
std::string refusal(const std::string& text) {
  try {
    build(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(GrainMotion, BadMotionKeysAreRefusedNamingTheKey) {
  const std::string grain =
      "[[grains]]\nspecies = \"s\"\nmaterial = \"glass\"\n"
      "positions = [[0.01, 0.01, 0.01]]\ndiameters = [2e-3]\n";
  const std::string eff = "[effects.gravity]\n";
  EXPECT_NE(refusal(kBox + grain + "velocities = [[0.1, 0, 0]]\nfixed = true\n" + eff + kRun)
                .find("'fixed'"),
            std::string::npos);
  EXPECT_NE(
      refusal(kBox + grain + "fixed = true\nprescribed = true\n" + eff + kRun).find("'fixed'"),
      std::string::npos);
  EXPECT_NE(
      refusal(kBox + grain + "omegas = [[1, 2, 3], [4, 5, 6]]\n" + eff + kRun).find("'omegas'"),
      std::string::npos);
  EXPECT_NE(refusal(kBox + grain + "fixed_each = [0.5]\n" + eff + kRun).find("'fixed_each'"),
            std::string::npos);
  EXPECT_NE(refusal("[domain]\n" + grain + eff + kRun).find("[[materials]]"), std::string::npos);
}
