// Hard cases of the coupling: a grain of half the liquid's density rising with virtual mass at
// the paper's steps (against the Stokes-plus-added-mass solution), a bed at packing 0.64 at the
// paper's CFD step, and cells half a grain wide.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/CouplingState.hpp"
#include "coupling/Drag.hpp"
#include "coupling/PressureGradientForce.hpp"
#include "coupling/VirtualMass.hpp"
#include "coupling/VoidFraction.hpp"
#include "dem/Gravity.hpp"
#include "sim/MakeEffect.hpp"
#include "sim/Simulation.hpp"
#include "tests/coupling/MockLiquid.hpp"
#include "tests/coupling/TestGrains.hpp"

namespace bedshear {
namespace {

// One grain of density rho_p in still liquid (one-way, so the liquid stays still): with Stokes
// drag, buoyancy through grad p and virtual mass C = 0.5 the vertical velocity is
// v = v_t (1 - exp(-t / tau)), v_t = (rho_p - rho_f) g d^2 / (18 mu), tau = (rho_p + C rho_f) d^2 /
// (18 mu).
// Returns the largest error over 6 ms relative to |v_t|.
double single_grain_against_stokes(double rho_p, double dt) {
  System sys;
  const double d = 0.003, mu = 0.651, rho_f = 931, g = 9.81;
  const Grid grid = Grid::box({0, 0, 0}, {0.012, 0.012, 0.03}, 4, 4, 10);
  sys.domain.lo = grid.lo;
  sys.domain.hi = grid.hi;
  sys.grains.add(0, {0.006, 0.006, 0.015}, d, rho_p, 0);
  sys.clock.dt = dt;
  sys.clock.coupling_interval = static_cast<int>(std::lround(1e-4 / dt));  // fluid step 1e-4 s
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(std::make_unique<test::MockLiquid>(sys, grid, true));
  effects.push_back(make_effect<Gravity>(sys));
  effects.push_back(make_effect<Drag>(sys, {{"law", std::string("stokes")}, {"two_way", false}}));
  effects.push_back(make_effect<PressureGradientForce>(sys));
  effects.push_back(make_effect<VirtualMass>(sys, {{"two_way", false}}));
  Simulation sim(std::move(sys), std::move(effects));
  const double vt = (rho_p - rho_f) * g * d * d / (18 * mu);  // negative: sinks; positive: rises
  const double tau = (rho_p + 0.5 * rho_f) * d * d / (18 * mu);
  double max_error = 0;
  for (int s = 0; s < 60; ++s) {
    sim.step();
    const double t = sim.system().clock.time;
    const double v = sim.system().grains.velocity[0].z;
    if (!std::isfinite(v)) return INFINITY;
    max_error = std::max(max_error, std::abs(v - (-vt) * (1 - std::exp(-t / tau))));
  }
  return max_error / std::abs(vt);
}

// The drag of a DEM step sees the velocity after the first half-kick, half a step old, so the
// integration error is first order in dt / tau; at the paper's step it is a few 1e-4 of v_t.
void expect_first_order_and_small(double rho_p) {
  const double tau = (rho_p + 0.5 * 931) * 9e-6 / (18 * 0.651);
  const double e1 = single_grain_against_stokes(rho_p, 1e-6);
  const double e2 = single_grain_against_stokes(rho_p, 2e-6);
  EXPECT_LT(e1, 1e-6 / tau);
  EXPECT_NEAR(std::log2(e2 / e1), 1.0, 0.1);
}

TEST(HardCases, GrainOfHalfTheLiquidDensityRisesWithVirtualMass) {
  expect_first_order_and_small(0.5 * 931);
}
TEST(HardCases, GlassGrainSettlesWithVirtualMass) {
  expect_first_order_and_small(2500);
}

TEST(HardCases, LightGrainTwoWayStaysBounded) {
  System sys;
  const Grid grid = Grid::box({0, 0, 0}, {0.006, 0.006, 0.03}, 2, 2, 10);
  sys.domain.lo = grid.lo;
  sys.domain.hi = grid.hi;
  sys.grains.add(0, {0.003, 0.003, 0.015}, 0.003, 0.5 * 931, 0);
  sys.clock.dt = 1e-6;
  sys.clock.coupling_interval = 100;
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(std::make_unique<test::MockLiquid>(sys, grid, true));
  effects.push_back(make_effect<Gravity>(sys));
  effects.push_back(make_effect<VoidFraction>(sys, {{"kernel", std::string("gaussian")}}));
  effects.push_back(make_effect<Drag>(sys));
  effects.push_back(make_effect<PressureGradientForce>(sys));
  effects.push_back(make_effect<VirtualMass>(sys));
  Simulation sim(std::move(sys), std::move(effects));
  // Without transport the liquid around the grain can only follow it: grain and liquid together
  // are pushed up by the buoyancy of the grain, at most (rho_f - rho_p) V g / (total mass).
  for (int s = 0; s < 50; ++s) {
    sim.step();
    const double v = sim.system().grains.velocity[0].z;
    ASSERT_TRUE(std::isfinite(v));
    ASSERT_LT(std::abs(v), 0.05);
  }
}

// A bed of packing 0.64 of 2 mm grains with liquid sheared through it, at the paper's CFD step
// (100 DEM steps of 1e-6 s), in cells half a grain wide and about a grain wide.
void dense_bed(const std::string& kernel, double cell) {
  System sys;
  const double d = 0.002;
  const int n = static_cast<int>(std::lround(0.008 / cell));
  const Grid grid = Grid::box({0, 0, 0}, {0.008, 0.008, 0.008}, n, n, n, 1.0, true);
  sys.domain.lo = grid.lo;
  sys.domain.hi = grid.hi;
  sys.domain.periodic[1] = true;
  sys.grains = test::lattice_grains(grid, d, 0.64, 0, 0.008);
  test::random_vectors(sys.grains.velocity, {0.01, 0.01, 0.01}, 2);
  sys.clock.dt = 1e-6;
  sys.clock.coupling_interval = 100;
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(std::make_unique<test::MockLiquid>(sys, grid, false));
  for (int k = 0; k < grid.nz; ++k)
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i)
        sys.fluid->u[grid.index(i, j, k)] = {0.02 * grid.zc(k) / 0.008, 0, 0};
  effects.push_back(make_effect<VoidFraction>(sys, {{"kernel", kernel}}));
  effects.push_back(make_effect<Drag>(sys));
  effects.push_back(make_effect<VirtualMass>(sys));
  Simulation sim(std::move(sys), std::move(effects));
  sim.initialise();
  const auto& f = *sim.system().fluid;
  const double alpha_min = 0.3;
  double vmax = 0;
  for (int s = 0; s < 20; ++s) {
    sim.step();
    for (double a : f.alpha) ASSERT_GE(a, alpha_min - 1e-12);
    vmax = 0;
    for (const auto& v : sim.system().grains.velocity) {
      ASSERT_TRUE(std::isfinite(norm(v)));
      vmax = std::max(vmax, norm(v));
    }
    for (const auto& x : f.u) ASSERT_TRUE(std::isfinite(norm(x)));
    // Drag only mixes velocities: nothing may exceed the initial largest speed.
    ASSERT_LT(vmax, 0.03);
  }
}

TEST(HardCases, DenseBedAtThePapersStepDividedHalfGrainCells) {
  dense_bed("divided", 0.001);
}
TEST(HardCases, DenseBedAtThePapersStepGaussianHalfGrainCells) {
  dense_bed("gaussian", 0.001);
}
TEST(HardCases, DenseBedAtThePapersStepDividedGrainCells) {
  dense_bed("divided", 0.002);
}

}  // namespace
}  // namespace bedshear
