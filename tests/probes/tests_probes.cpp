// Probes against independent values: the floor carries a settled bed's weight; the grains'
// momentum changes by their weight's impulse minus the walls' impulses; plane Couette flow has
// the flow rate U H W / 2, the velocity U z / H and the wall shear mu U / H on floor and lid.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "common/Error.hpp"
#include "effects/Registry.hpp"
#include "scene/Build.hpp"
#include "scene/SceneReader.hpp"

using namespace bedshear;

namespace {

std::unique_ptr<Simulation> build(const std::string& text) {
  std::vector<std::string> warnings;
  const auto reg = builtin_effects();
  return build_simulation(parse_scene(text, "scene.toml", reg), reg, warnings);
}

std::map<std::string, double> probes(const Simulation& sim) {
  std::map<std::string, double> out;
  for (const auto& e : sim.effects()) e->probe(sim.system(), out);
  return out;
}

void run_to(Simulation& sim, double t) {
  while (sim.system().clock.time + 0.5 * sim.system().clock.dt < t) sim.step();
}

const std::string kBox = R"(
[domain]
size = [0.02, 0.02, 0.02]
periodic_x = false
lid = false
[[materials]]
name = "glass"
)";

}  // namespace

// Four 2 mm grains dropped side by side (apart) onto the floor come to rest within 0.05 s
// (e = 0.051): they then push the floor down with 4 m g, the other walls not at all.
TEST(Probes, WallForceMatchesTheWeightOfASettledBed) {
  auto sim = build(kBox + R"(
[[grains]]
species = "s"
material = "glass"
positions = [[0.005, 0.005, 0.0015], [0.015, 0.005, 0.0012], [0.005, 0.015, 0.0018], [0.015, 0.015, 0.0011]]
diameters = [2e-3]
[effects.gravity]
[effects.contacts]
[effects.walls]
[probes.wall_force]
[run]
dt = 1e-6
coupling_interval = 100
end_time = 0.05
)");
  run_to(*sim, 0.05);
  const auto p = probes(*sim);
  const double weight = 4 * 2500 * std::numbers::pi / 6 * 8e-9 * 9.81;
  EXPECT_NEAR(p.at("wall_force/floor/z"), -weight, 1e-6 * weight);
  for (const char* w : {"x_low", "x_high", "y_low", "y_high", "lid"})
    EXPECT_EQ(p.at(std::string("wall_force/") + w + "/z"), 0.0) << w;
}

// Twenty grains falling and colliding in a closed box: sum m v changes by M g t minus the
// impulses the walls took, to round-off (velocity Verlet conserves momentum exactly between
// the grains, and the probe integrates the walls' forces as Verlet applies them).
TEST(Probes, MomentumBudgetClosesWithTheWallImpulses) {
  auto sim = build(kBox + R"(
[[grains]]
species = "s"
material = "glass"
count = 20
diameter = 2e-3
region_lo = [0.0, 0.0, 0.0]
region_hi = [0.02, 0.02, 0.01]
seed = 3
[effects.gravity]
[effects.contacts]
[effects.walls]
[probes.wall_force]
[probes.momentum]
[run]
dt = 1e-6
coupling_interval = 10
end_time = 0.03
)");
  const auto p0 = probes(*sim);
  run_to(*sim, 0.03);
  const auto p = probes(*sim);
  const double t = sim->system().clock.time;
  double M = 0;
  for (double m : sim->system().grains.mass) M += m;
  EXPECT_LT(p.at("wall_force/floor/impulse_z"), -0.5 * M * 9.81 * t);  // they did land
  const char* xyz[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    double walls = 0;
    for (const char* w : {"x_low", "x_high", "y_low", "y_high", "floor", "lid"})
      walls += p.at(std::string("wall_force/") + w + "/impulse_" + xyz[a]);
    const std::string pa = std::string("momentum/grains_") + xyz[a];
    const double expected = (a == 2 ? -M * 9.81 * t : 0.0) - walls;
    EXPECT_NEAR(p.at(pa) - p0.at(pa), expected, 1e-10 * M * 9.81 * t) << xyz[a];
  }
}

// Plane Couette flow (periodic in x and y), lid at U = 0.01 m/s, H = 0.01 m, after 0.5 s
// (about 3.5 diffusion times H^2 / nu: the slowest transient has decayed to 1e-14 of U):
// Q = U H W / 2 through any plane, u(z) = U z / H, floor and lid shear mu U / H L W.
TEST(Probes, CouetteFlowRateVelocityAndWallShear) {
  auto sim = build(R"(
[domain]
size = [0.02, 0.01, 0.01]
periodic_y = true
lid_velocity = [[0.0, 0.01]]
[effects.fluid]
cells = [2, 2, 8]
z_stretch = 2.0
[effects.walls]
[probes.flow_rate]
x = [0.003, 0.0175]
[probes.fluid_velocity]
points = [[0.004, 0.002, 0.0025], [0.013, 0.007, 0.0071]]
[probes.wall_force]
[probes.momentum]
[run]
dt = 1e-3
end_time = 0.5
)");
  run_to(*sim, 0.5);
  const auto p = probes(*sim);
  const double U = 0.01, H = 0.01, W = 0.01, L = 0.02, mu = 0.651;
  for (const char* q : {"flow_rate/0", "flow_rate/1"})
    EXPECT_NEAR(p.at(q), U * H * W / 2, 1e-9 * U * H * W) << q;
  EXPECT_NEAR(p.at("fluid_velocity/0/x"), U * 0.0025 / H, 1e-9 * U);
  EXPECT_NEAR(p.at("fluid_velocity/1/x"), U * 0.0071 / H, 1e-9 * U);
  EXPECT_NEAR(p.at("fluid_velocity/1/z"), 0.0, 1e-9 * U);
  const double shear = mu * U / H * L * W;
  EXPECT_NEAR(p.at("wall_force/floor/liquid_x"), shear, 1e-9 * shear);
  EXPECT_NEAR(p.at("wall_force/lid/liquid_x"), -shear, 1e-9 * shear);
  EXPECT_NEAR(p.at("momentum/liquid_x"), 931 * U / 2 * L * W * H, 1e-9 * 931 * U * L * W * H);
}

// A lid-driven duct (walls at y = 0, W and z = 0, lid at z = H; periodic in x) at steady state,
// 40 diffusion times H^2 / nu: the liquid's momentum in x no longer changes, so the shear forces
// of the floor, the two side walls and the lid on it balance, to round-off of the steady state.
TEST(Probes, DuctWallShearsBalanceAtSteadyState) {
  auto sim = build(R"(
[domain]
size = [0.004, 0.004, 0.003]
lid_velocity = [[0.0, 0.01]]
[effects.fluid]
cells = [1, 8, 6]
[effects.walls]
[probes.wall_force]
[run]
dt = 1e-3
end_time = 0.5
)");
  run_to(*sim, 0.5);
  const auto p = probes(*sim);
  const double lid = p.at("wall_force/lid/liquid_x");
  const double others = p.at("wall_force/floor/liquid_x") + p.at("wall_force/y_low/liquid_x") +
                        p.at("wall_force/y_high/liquid_x");
  EXPECT_LT(lid, 0.0);
  EXPECT_GT(p.at("wall_force/y_low/liquid_x"), 0.0);
  EXPECT_NEAR(p.at("wall_force/y_low/liquid_x"), p.at("wall_force/y_high/liquid_x"),
              1e-10 * -lid);  // the duct is symmetric in y (round-off of the solves)
  EXPECT_NEAR(lid + others, 0.0, 1e-9 * -lid);
}

// Couette start-up (liquid only, periodic in x and y, lid at 0.01 m/s from rest) over 10 ms, a
// fifteenth of the diffusion time H^2 / nu: the liquid's momentum grows by the impulses of the
// lid and the floor on it, sum rho u V = -(floor + lid liquid_impulse_x), which the probe takes
// by the trapezoid rule over each fluid step: the gap closes at second order in the step.
namespace {

double couette_budget_gap(double fluid_dt) {
  auto sim = build(R"(
[domain]
size = [0.02, 0.01, 0.01]
periodic_y = true
lid_velocity = [[0.0, 0.01]]
[effects.fluid]
cells = [2, 2, 8]
z_stretch = 2.0
[effects.walls]
[probes.wall_force]
[probes.momentum]
[run]
dt = )" + std::to_string(fluid_dt) +
                   R"(
end_time = 0.01
)");
  const double p0 = probes(*sim).at("momentum/liquid_x");
  run_to(*sim, 0.01);
  const auto p = probes(*sim);
  const double gained = p.at("momentum/liquid_x") - p0;
  const double impulses =
      p.at("wall_force/floor/liquid_impulse_x") + p.at("wall_force/lid/liquid_impulse_x");
  EXPECT_GT(gained, 0.0);
  return std::fabs(gained + impulses) / gained;
}

}  // namespace

TEST(Probes, LiquidMomentumBudgetClosesAtSecondOrderInTheFluidStep) {
  const double e1 = couette_budget_gap(2e-4), e2 = couette_budget_gap(1e-4),
               e3 = couette_budget_gap(5e-5);
  std::printf(
      "Couette start-up, relative budget gap at fluid steps 2e-4, 1e-4, 5e-5 s: "
      "%.3e %.3e %.3e, slopes %.3f %.3f\n",
      e1, e2, e3, std::log2(e1 / e2), std::log2(e2 / e3));
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.2);
  EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.2);
  EXPECT_LT(e3, 1e-3);
}

TEST(Probes, ProbeWithoutTheEffectItNeedsIsRefused) {
  const std::string grains =
      "[[grains]]\nspecies = \"s\"\nmaterial = \"glass\"\n"
      "positions = [[0.01, 0.01, 0.01]]\ndiameters = [2e-3]\n";
  const std::string run = "[run]\ndt = 1e-6\nend_time = 1e-3\n";
  auto message = [&](const std::string& probe) {
    try {
      build(kBox + grains + "[effects.gravity]\n" + probe + run);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("[probes.flow_rate]\nx = [0.01]\n").find("needs effect 'fluid'"),
            std::string::npos);
  EXPECT_NE(message("[probes.wall_force]\n").find("needs effect 'walls'"), std::string::npos);
  EXPECT_NE(message("[probes.wall_forse]\n").find("did you mean 'wall_force'"), std::string::npos);
}
