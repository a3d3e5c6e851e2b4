// The energy probe against independent values: a head-on Hertz collision keeps kinetic +
// elastic with e = 1 and dissipates (1 - e^2) of its kinetic energy with e < 1; a settling
// column turns the work of gravity into kinetic, elastic and dissipated energy; a grain slid
// over the floor dissipates mu N times the slip. The probe reads the contacts only: the same
// run with and without it gives the same bits.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>

#include "tests/TwoGrains.hpp"

using namespace bedshear;

namespace {

std::string num(double x) {
  return fmt::format("{:.17g}", x);
}

std::map<std::string, double> probes(const Simulation& sim) {
  std::map<std::string, double> out;
  for (const auto& e : sim.effects()) e->probe(sim.system(), out);
  return out;
}

// Two 3 mm glass grains closing head-on at 0.2 m/s in free space; they touch after 1 ms and
// part about 0.1 ms later (Hertz contact time at 0.2 m/s).
std::string collision(double e, double dt) {
  return R"(
[domain]
size = [0.02, 0.02, 0.02]
[[materials]]
name = "glass"
friction = 0.0
restitution = )" +
         num(e) + R"(
[[grains]]
species = "s"
material = "glass"
positions = [[0.0084, 0.01, 0.01], [0.0116, 0.01, 0.01]]
velocities = [[0.1, 0.0, 0.0], [-0.1, 0.0, 0.0]]
diameters = [3e-3]
[effects.contacts]
[probes.energy]
[run]
dt = )" + num(dt) +
         R"(
end_time = 2e-3
)";
}

struct Collision {
  double ke_in, ke_out, dissipated, max_elastic, max_drift;  // J; drift of kinetic + elastic
};

Collision collide(double e, double dt) {
  auto sim = test::build_scene(collision(e, dt));
  sim->initialise();
  Collision c{};
  c.ke_in = probes(*sim).at("energy/kinetic");
  while (sim->system().clock.time + 0.5 * dt < 2e-3) {
    sim->step();
    const auto p = probes(*sim);
    c.max_elastic = std::max(c.max_elastic, p.at("energy/elastic"));
    if (e == 1.0)
      c.max_drift = std::max(c.max_drift,
                             std::fabs(p.at("energy/kinetic") + p.at("energy/elastic") - c.ke_in));
  }
  const auto p = probes(*sim);
  EXPECT_EQ(p.at("energy/elastic"), 0.0);  // apart again
  c.ke_out = p.at("energy/kinetic");
  c.dissipated = p.at("energy/dissipated");
  return c;
}

}  // namespace

// Velocity Verlet keeps the energy of a conservative contact to O(dt^2): the drift of kinetic +
// elastic during the contact falls fourfold per halved step; 1e-6 s is about t_c / 100.
TEST(Energy, ElasticCollisionKeepsKineticPlusElastic) {
  const Collision a = collide(1.0, 1e-6), b = collide(1.0, 0.5e-6);
  std::printf("e = 1: max elastic / KE %.4f, max drift / KE %.3e (dt 1e-6), %.3e (dt 5e-7)\n",
              a.max_elastic / a.ke_in, a.max_drift / a.ke_in, b.max_drift / b.ke_in);
  EXPECT_GT(a.max_elastic, 0.99 * a.ke_in);  // at the turn it is all stored
  EXPECT_EQ(a.dissipated, 0.0);
  EXPECT_LT(a.max_drift, 3e-4 * a.ke_in);
  EXPECT_NEAR(std::log2(a.max_drift / b.max_drift), 2.0, 0.3);
  EXPECT_NEAR(a.ke_out, a.ke_in, 1e-4 * a.ke_in);
}

// The dissipated energy is the kinetic energy lost, to the integrator's error (1e-3 of KE_in at
// dt = 1e-6 s), and that is (1 - e^2) KE_in to the restitution's own accuracy (docs/dem.md).
TEST(Energy, DampedCollisionDissipatesTheKineticEnergyLost) {
  for (double e : {0.5, 0.051}) {
    const Collision c = collide(e, 1e-6);
    std::printf("e = %g: dissipated / KE_in %.6f, (KE_in - KE_out) / KE_in %.6f, 1 - e^2 %.6f\n", e,
                c.dissipated / c.ke_in, (c.ke_in - c.ke_out) / c.ke_in, 1 - e * e);
    EXPECT_NEAR(c.dissipated, c.ke_in - c.ke_out, 1e-3 * c.ke_in) << e;
    EXPECT_NEAR(c.ke_in - c.ke_out, (1 - e * e) * c.ke_in, 1e-3 * c.ke_in) << e;
  }
}

namespace {

// Fifteen 2 mm grains dropped into a narrow closed box (periodic in x) settle on the floor:
// the work of gravity goes into kinetic, elastic and dissipated energy.
std::string column(double dt, bool probe, double mu = 0.6) {
  return R"(
[domain]
size = [0.006, 0.006, 0.03]
lid = false
[[materials]]
name = "glass"
restitution = 0.5
friction = )" +
         num(mu) + R"(
[[grains]]
species = "s"
material = "glass"
count = 15
diameter = 2e-3
region_lo = [0.0, 0.0, 0.005]
region_hi = [0.006, 0.006, 0.03]
seed = 7
[effects.gravity]
[effects.contacts]
[effects.walls]
)" + std::string(probe ? "[probes.energy]\n" : "") +
         "[run]\ndt = " + num(dt) + "\nend_time = 0.06\n";
}

struct Budget {
  double gap, work_gravity, kinetic, dissipated;
};

Budget settle(double dt, double mu) {
  const double t_end = 0.06;
  auto sim = test::build_scene(column(dt, true, mu));
  sim->initialise();
  const double b0 = probes(*sim).at("energy/balance");
  while (sim->system().clock.time + 0.5 * dt < t_end) sim->step();
  const auto p = probes(*sim);
  return {std::fabs(p.at("energy/balance") - b0), p.at("energy/work_gravity"),
          p.at("energy/kinetic"), p.at("energy/dissipated")};
}

}  // namespace

// Without friction every term is smooth and the gap closes at second order (1e-3 of the work
// at dt = 1e-6 s). With friction (mu = 0.6) it closes at first order at least: the law's spring
// is not smooth where a contact starts sliding at once (docs/output.md, "The energy budget").
TEST(Energy, SettlingColumnTurnsTheWorkOfGravityIntoKineticElasticAndDissipated) {
  for (double mu : {0.0, 0.6}) {
    const Budget a = settle(2e-6, mu), b = settle(1e-6, mu), c = settle(0.5e-6, mu);
    std::printf(
        "settling column, mu = %g: work of gravity %.6e J, kinetic %.3e J, dissipated "
        "%.6e J; gap / work %.3e (dt 2e-6), %.3e (1e-6), %.3e (5e-7); slopes %.2f %.2f\n",
        mu, b.work_gravity, b.kinetic, b.dissipated, a.gap / a.work_gravity, b.gap / b.work_gravity,
        c.gap / c.work_gravity, std::log2(a.gap / b.gap), std::log2(b.gap / c.gap));
    EXPECT_GT(b.dissipated, 0.3 * b.work_gravity);  // they did land and collide
    if (mu == 0.0) {
      EXPECT_NEAR(std::log2(a.gap / b.gap), 2.0, 0.3);
      EXPECT_NEAR(std::log2(b.gap / c.gap), 2.0, 0.3);
      EXPECT_LT(b.gap, 1e-3 * b.work_gravity);
    } else {
      EXPECT_GT(std::log2(a.gap / b.gap), 1.0);
      EXPECT_GT(std::log2(b.gap / c.gap), 1.0);
      EXPECT_LT(c.gap, 1e-2 * c.work_gravity);
    }
  }
}

TEST(Energy, TheProbeChangesNoBitOfTheTrajectory) {
  auto with = test::build_scene(column(1e-6, true)),
       without = test::build_scene(column(1e-6, false));
  EXPECT_NE(with->system().energy, nullptr);
  EXPECT_EQ(without->system().energy, nullptr);  // nothing is tallied without the probe
  for (int s = 0; s < 50000; ++s) {
    with->step();
    without->step();
  }
  const GrainSet &a = with->system().grains, &b = without->system().grains;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_GT(probes(*with).at("energy/dissipated"), 0.0);  // they collided
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.position[i][k]),
                std::bit_cast<std::uint64_t>(b.position[i][k]));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.velocity[i][k]),
                std::bit_cast<std::uint64_t>(b.velocity[i][k]));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.omega[i][k]),
                std::bit_cast<std::uint64_t>(b.omega[i][k]));
    }
}

namespace {

// A 3 mm glass grain on the floor of a half-space glass wall (E* = E / (2 (1 - nu^2)),
// G* = E / (4 (2 - nu) (1 + nu))), pressed in by d0 and started sliding at v0.
constexpr double kE = 0.46e9, kNu = 0.245, kR = 1.5e-3, kMu = 0.5;
constexpr double kEstar = kE / (2 * (1 - kNu * kNu)), kGstar = kE / (4 * (2 - kNu) * (1 + kNu));

std::string slider(double z, double v0, bool prescribed) {
  return R"(
[domain]
size = [0.01, 0.01, 0.01]
lid = false
[[materials]]
name = "glass"
friction = )" +
         num(kMu) + R"(
[[grains]]
species = "s"
material = "glass"
positions = [[0.005, 0.005, )" +
         num(z) + R"(]]
velocities = [[)" +
         num(v0) +
         R"(, 0.0, 0.0]]
diameters = [3e-3]
)" + (prescribed ? "prescribed = true\n" : "[effects.gravity]\n") +
         R"([effects.walls]
[probes.energy]
[run]
dt = 1e-6
end_time = 0.01
)";
}

}  // namespace

// Held at its overlap d0 and moved at v0, the grain's normal force is Hertz's F_n = 4/3 E*
// sqrt(R) d0^(3/2) throughout. It slides from the start (the tangential damping alone exceeds
// mu F_n, so the law sets the spring at once to carry mu F_n: mu F_n / S_t, S_t = 8 G* sqrt(R d0))
// and friction dissipates mu F_n v0 T. What the holding does on the grain is what it dissipates,
// to round-off.
TEST(Energy, PrescribedSlidingOnTheFloorDissipatesMuNTimesTheSlip) {
  const double d0 = 1e-6, v0 = 0.01, T = 0.01;
  auto sim = test::build_scene(slider(kR - d0, v0, true));
  sim->initialise();  // the state's own contact forces: the grain starts pressed in
  const double b0 = probes(*sim).at("energy/balance");
  while (sim->system().clock.time + 0.5e-6 < T) sim->step();
  const auto p = probes(*sim);
  const double fn = 4.0 / 3.0 * kEstar * std::sqrt(kR) * std::pow(d0, 1.5);
  const double st = 8 * kGstar * std::sqrt(kR * d0);
  const double expected = kMu * fn * v0 * T;
  EXPECT_NEAR(p.at("energy/dissipated_friction"), expected, 1e-9 * expected);
  EXPECT_NEAR(p.at("energy/elastic_tangential"), 0.5 * st * std::pow(kMu * fn / st, 2),
              1e-9 * expected);
  EXPECT_NEAR(p.at("energy/elastic_normal"), 0.4 * fn * d0, 1e-12 * fn * d0);
  EXPECT_NEAR(p.at("energy/work_held"), expected, 1e-9 * expected);
  EXPECT_NEAR(p.at("energy/balance"), b0, 1e-9 * expected);
}

// A free grain resting on the floor (its weight balanced by Hertz: m g = 4/3 E* sqrt(R) d^(3/2))
// started sliding at v0 without spin: friction mu m g slows it and spins it up until it rolls,
// at 5/7 v0, after slipping v0^2 / (7 mu g); friction dissipates m v0^2 / 7.
TEST(Energy, AGrainSlidingIntoRollingDissipatesASeventhOfMV0Squared) {
  const double v0 = 0.05, m = 2500 * std::numbers::pi / 6 * 27e-9, g = 9.81;
  const double d = std::pow(m * g / (4.0 / 3.0 * kEstar * std::sqrt(kR)), 2.0 / 3.0);
  auto sim = test::build_scene(slider(kR - d, v0, false));
  while (sim->system().clock.time + 0.5e-6 < 0.01) sim->step();
  const auto p = probes(*sim);
  const double expected = m * v0 * v0 / 7;
  std::printf(
      "sliding into rolling: friction %.6e J, damping %.3e J, m v0^2 / 7 = %.6e J, "
      "v / v0 = %.6f\n",
      p.at("energy/dissipated_friction"), p.at("energy/dissipated_damping"), expected,
      sim->system().grains.velocity[0].x / v0);
  EXPECT_NEAR(sim->system().grains.velocity[0].x, 5.0 / 7.0 * v0, 1e-3 * v0);
  EXPECT_NEAR(p.at("energy/dissipated_friction"), expected, 1e-3 * expected);
}
