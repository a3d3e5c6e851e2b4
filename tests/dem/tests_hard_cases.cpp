// Hard cases that must stay stable: heavy damping at high speed, a step near
// the stability bound, overlapping insertion, grains dragged by the moving lid.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/ContactLawTable.hpp"
#include "dem/DemSimulation.hpp"
#include "dem/RayleighTime.hpp"
#include "dem/Walls.hpp"
#include "tests/dem/FallingBed.hpp"

namespace bedshear {
namespace {

Domain box(bool lid) {
  Domain d = test::open_box();
  d.lid = lid;
  return d;
}

// Sphere dropped on the floor at `speed`; returns the rebound normal speed ratio and checks
// that the state stayed finite and the energy never exceeded the initial energy by `slack`.
double wall_rebound(double e, double speed, double dt, const std::string& tensile, double slack) {
  Material m;
  m.restitution = e;
  System s = single_material_system(m, box(false), dt);
  s.grains.add(0, {0.01, 0.01, 1.0005e-3}, 2e-3, 2500, 0, {0, 0, -speed});
  DemOptions o;
  o.tensile = tensile;
  o.max_impact_speed = speed;
  Simulation sim = make_dem_simulation(std::move(s), o);
  sim.initialise();
  const GrainSet& g = sim.system().grains;
  const double e0 = g.kinetic_energy();
  const double E =
      effective_youngs(m.youngs_modulus, m.poisson_ratio, m.youngs_modulus, m.poisson_ratio);
  for (int k = 0; k < 4000 && !(g.velocity[0].z > 0 && g.position[0].z > 1.001e-3); ++k) {
    sim.step();
    const double d = std::max(0.0, 1e-3 - g.position[0].z);
    const double energy = g.kinetic_energy() + 8.0 / 15.0 * E * std::sqrt(1e-3) * std::pow(d, 2.5);
    EXPECT_TRUE(std::isfinite(energy));
    EXPECT_LE(energy, e0 * (1 + slack));
  }
  return g.velocity[0].z / speed;
}

TEST(HardCases, HeavyDampingAtHighImpactSpeed) {
  // e = 0.051 at 1 m/s (twice the re-suspension lid speed), paper step: stable and within 1 %.
  EXPECT_NEAR(wall_rebound(0.051, 1.0, 1e-6, "kept", 1e-9), 0.051, 0.01 * 0.051);
  EXPECT_NEAR(wall_rebound(0.051, 1.0, 1e-6, "clipped", 1e-9), 0.051, 0.01 * 0.051);
}

TEST(HardCases, StepNearTheStabilityBound) {
  Material m;
  for (double e : {1.0, 0.051}) {
    m.restitution = e;
    const double E =
        effective_youngs(m.youngs_modulus, m.poisson_ratio, m.youngs_modulus, m.poisson_ratio);
    const double mass = 2500 * 4.0 / 3.0 * std::numbers::pi * 1e-9;
    const double damp = restitution_damping(e, false);
    const double bound = hertz_stable_step(E, 1e-3, mass, damp, 1.0);
    // At 80 % of the refused step the impact takes only a few steps and is not accurate, but
    // it must be stable: the energy sampled at the steps departs from Verlet's conserved shadow
    // energy by O((omega dt)^2), not exponentially, so it stays below twice the initial energy,
    // and the damped rebound does not gain energy.
    const double r = wall_rebound(e, 1.0, 0.8 * bound, "kept", 1.0);
    EXPECT_TRUE(std::isfinite(r));
    EXPECT_GT(r, 0.0);
    EXPECT_LT(r, e == 1.0 ? 1.2 : 1.0);
  }
}

TEST(HardCases, OverlappingInsertionDoesNotExplode) {
  // A 4 x 4 x 3 lattice of 2 mm grains 1.8 mm apart (10 % overlaps), heavy damping, walls.
  Material m;
  System s = single_material_system(m, box(false), 1e-6);
  long long id = 0;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      for (int c = 0; c < 3; ++c)
        s.grains.add(id++, {0.006 + 1.8e-3 * a, 0.006 + 1.8e-3 * b, 0.0009 + 1.8e-3 * c}, 2e-3,
                     2500, 0);
  // Elastic energy stored in the overlaps: an upper bound of the kinetic energy to come.
  const double E =
      effective_youngs(m.youngs_modulus, m.poisson_ratio, m.youngs_modulus, m.poisson_ratio);
  double pe = 0;
  for (std::size_t i = 0; i < s.grains.size(); ++i) {
    for (std::size_t j = i + 1; j < s.grains.size(); ++j) {
      const double d = 2e-3 - norm(s.grains.position[i] - s.grains.position[j]);
      if (d > 0) pe += 8.0 / 15.0 * E * std::sqrt(0.5e-3) * std::pow(d, 2.5);
    }
    const double dw = 1e-3 - s.grains.position[i].z;
    if (dw > 0) pe += 8.0 / 15.0 * E * std::sqrt(1e-3) * std::pow(dw, 2.5);
  }
  Simulation sim = make_dem_simulation(std::move(s));
  const GrainSet& g = sim.system().grains;
  double ke_max = 0;
  for (int k = 0; k < 20000; ++k) {
    sim.step();
    ke_max = std::max(ke_max, g.kinetic_energy());
  }
  EXPECT_GT(ke_max, 0.0);
  EXPECT_LT(ke_max, pe);
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_TRUE(std::isfinite(g.position[i].x));
    EXPECT_GT(g.position[i].z, 0.0);
    EXPECT_LT(g.position[i].z, 0.02);
    EXPECT_GT(g.position[i].y, 0.0);
    EXPECT_LT(g.position[i].y, 0.02);
  }
}

TEST(HardCases, GrainDraggedByTheMovingLid) {
  // Gravity upwards presses a grain against the lid moving at the re-suspension speed.
  Material m;
  Domain d = box(true);
  d.lid_schedule.t = {0.0};
  d.lid_schedule.u = {0.534};
  System s = single_material_system(m, d, 1e-6);
  s.grains.add(0, {0.01, 0.01, 0.02 - 1.0e-3}, 2e-3, 2500, 0);
  DemOptions o;
  o.gravity = true;
  o.g = {0, 0, 9.81};
  Simulation sim = make_dem_simulation(std::move(s), o);
  const GrainSet& g = sim.system().grains;
  double vmax = 0;
  for (int k = 0; k < 100000; ++k) {
    sim.step();
    vmax = std::max(vmax, g.velocity[0].x);
    ASSERT_TRUE(std::isfinite(g.position[0].x));
    ASSERT_LT(g.position[0].z, 0.02);
  }
  EXPECT_GT(dynamic_cast<const Walls*>(sim.find("walls"))->contact_count(), 0u);
  // Friction mu m g at the top contact accelerates and spins it until the top point moves with
  // the lid, v + w r = U with w r = 5/2 v: then it rolls at v = 2/7 U (after 2U/(7 mu g) = 26 ms).
  EXPECT_GT(g.velocity[0].x, 0.0);
  EXPECT_LE(vmax, 0.534 * (1 + 1e-9));
  EXPECT_NEAR(g.velocity[0].x, 2.0 / 7.0 * 0.534, 0.01 * 0.534);
}

}  // namespace
}  // namespace bedshear
