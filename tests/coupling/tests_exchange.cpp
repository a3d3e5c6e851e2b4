// Momentum exchange: with the liquid advanced exactly by the FluidField contract (MockLiquid),
// the total momentum of liquid and grains stays constant to round-off in a box periodic in x and
// y, with grains crossing the periodic sides, drag on the current grain velocity at every DEM
// step, and virtual mass with its implicit added mass. Any subset of the coupling effects runs.
#include <gtest/gtest.h>

#include "coupling/CouplingState.hpp"
#include "coupling/Drag.hpp"
#include "coupling/PressureGradientForce.hpp"
#include "coupling/VirtualMass.hpp"
#include "coupling/ViscousForce.hpp"
#include "coupling/VoidFraction.hpp"
#include "sim/MakeEffect.hpp"
#include "sim/Simulation.hpp"
#include "tests/coupling/MockLiquid.hpp"
#include "tests/coupling/TestGrains.hpp"

namespace bedshear {
namespace {

struct Box {
  System sys;
  Grid grid;
  Box(int n_grains, double dt, int interval) {
    grid = Grid::box({0, 0, 0}, {0.012, 0.009, 0.015}, 6, 5, 7, 1.5, true);
    sys.domain.lo = grid.lo;
    sys.domain.hi = grid.hi;
    sys.domain.periodic[0] = sys.domain.periodic[1] = true;
    sys.grains = test::random_grains(grid, n_grains, 0.002, 3);
    test::random_vectors(sys.grains.velocity, {0.2, 0.2, 0.01}, 5);
    sys.clock.dt = dt;
    sys.clock.coupling_interval = interval;
  }
};

// Momentum of the grains after the half-kick still owed by velocity Verlet for the last force.
Vec3 grain_momentum_after_pending_kick(const System& sys, std::vector<Vec3>& v_star) {
  const GrainSet& g = sys.grains;
  Vec3 p;
  v_star.resize(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    v_star[i] = g.velocity[i] + (0.5 * sys.clock.dt / (g.mass[i] + g.added_mass[i])) * g.force[i];
    p += g.mass[i] * v_star[i];
  }
  return p;
}

void run_and_check_conservation(const std::string& kernel, bool virtual_mass,
                                const std::string& self_induced = "none") {
  Box box(40, 2e-5, 10);
  System& sys = box.sys;
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(std::make_unique<test::MockLiquid>(sys, box.grid, false));
  test::random_vectors(sys.fluid->u, {0.1, 0.1, 0.1}, 9);
  effects.push_back(make_effect<VoidFraction>(sys, {{"kernel", kernel}}));
  effects.push_back(make_effect<Drag>(sys, {{"self_induced", self_induced}}));
  if (virtual_mass) effects.push_back(make_effect<VirtualMass>(sys));
  Simulation sim(std::move(sys), std::move(effects));
  sim.initialise();
  auto* drag = dynamic_cast<Drag*>(sim.find("drag"));
  auto* vm = dynamic_cast<VirtualMass*>(sim.find("virtual_mass"));
  std::vector<Vec3> v_star;
  auto total = [&] {
    const System& s = sim.system();
    Vec3 p = test::MockLiquid::momentum(*s.fluid) + grain_momentum_after_pending_kick(s, v_star) -
             drag->pending_impulse(s);
    if (vm) p -= vm->pending_impulse(s, v_star);
    return p;
  };
  double scale = 0;
  for (std::size_t i = 0; i < sim.system().grains.size(); ++i)
    scale += sim.system().grains.mass[i] * norm(sim.system().grains.velocity[i]);
  const Vec3 p0 = total();
  bool crossed = false;
  for (int step = 0; step < 40; ++step) {
    const Vec3 before = sim.system().grains.position[0];
    sim.step();
    crossed = crossed || std::abs(sim.system().grains.position[0].x - before.x) > 0.006;
    const Vec3 p = total();
    EXPECT_NEAR(p.x, p0.x, 1e-13 * scale) << "step " << step;
    EXPECT_NEAR(p.y, p0.y, 1e-13 * scale) << "step " << step;
    EXPECT_NEAR(p.z, p0.z, 1e-13 * scale) << "step " << step;
  }
  // The exchange did something: grains slowed by a fair fraction.
  double after = 0;
  for (std::size_t i = 0; i < sim.system().grains.size(); ++i)
    after += sim.system().grains.mass[i] * norm(sim.system().grains.velocity[i]);
  EXPECT_LT(after, 0.9 * scale);
}

TEST(Exchange, DragConservesMomentumCentreKernel) {
  run_and_check_conservation("centre", false);
}
TEST(Exchange, DragConservesMomentumDividedKernel) {
  run_and_check_conservation("divided", false);
}
TEST(Exchange, DragAndVirtualMassConserveMomentumGaussianKernel) {
  run_and_check_conservation("gaussian", true);
}

TEST(Exchange, DragWithSelfInducedCorrectionConservesMomentum) {
  // The corrected velocity is used on both sides: the liquid takes K (u - u_self - v_p).
  run_and_check_conservation("gaussian", true, "balachandar2019");
  run_and_check_conservation("divided", false, "balachandar2019");
}

TEST(Exchange, BetaSpreadsEachGrainsCoefficientWithItsWeights) {
  // Sum over cells of beta dV is the sum of the grains' K; beta_up dV sums K v.
  Box box(25, 1e-5, 5);
  System& sys = box.sys;
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(std::make_unique<test::MockLiquid>(sys, box.grid, false));
  effects.push_back(make_effect<VoidFraction>(sys, {{"kernel", std::string("gaussian")}}));
  effects.push_back(make_effect<Drag>(sys, {{"law", std::string("stokes")}}));
  Simulation sim(std::move(sys), std::move(effects));
  sim.initialise();
  const System& s = sim.system();
  const FluidField& f = *s.fluid;
  double sum_beta = 0;
  Vec3 sum_up;
  for (int k = 0; k < f.grid.nz; ++k)
    for (int j = 0; j < f.grid.ny; ++j)
      for (int i = 0; i < f.grid.nx; ++i) {
        sum_beta += f.beta[f.grid.index(i, j, k)] * f.grid.volume(k);
        sum_up += f.grid.volume(k) * f.beta_up[f.grid.index(i, j, k)];
      }
  double sum_k = 0;
  Vec3 sum_kv;
  for (std::size_t i = 0; i < s.grains.size(); ++i) {
    const double K = 3 * std::numbers::pi * f.viscosity * 2 * s.grains.radius[i];
    sum_k += K;
    sum_kv += K * s.grains.velocity[i];
  }
  EXPECT_NEAR(sum_beta / sum_k, 1.0, 1e-13);
  EXPECT_NEAR(norm(sum_up - sum_kv) / norm(sum_kv), 0.0, 1e-13);
}

TEST(Exchange, AnySubsetOfCouplingEffectsRuns) {
  const std::vector<std::string> names{"void_fraction", "drag", "pressure_gradient",
                                       "viscous_force", "virtual_mass"};
  for (unsigned mask = 0; mask < 32; ++mask) {
    Box box(10, 1e-5, 10);
    System& sys = box.sys;
    sys.gravity = {0, 0, -9.81};
    std::vector<std::unique_ptr<Effect>> effects;
    effects.push_back(std::make_unique<test::MockLiquid>(sys, box.grid, true));
    if (mask & 1) effects.push_back(make_effect<VoidFraction>(sys));
    if (mask & 2) effects.push_back(make_effect<Drag>(sys));
    if (mask & 4) effects.push_back(make_effect<PressureGradientForce>(sys));
    if (mask & 8) effects.push_back(make_effect<ViscousForce>(sys));
    if (mask & 16) effects.push_back(make_effect<VirtualMass>(sys));
    Simulation sim(std::move(sys), std::move(effects));
    for (int s = 0; s < 5; ++s) sim.step();
    for (const auto& v : sim.system().grains.velocity)
      EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)) << mask;
    for (const auto& u : sim.system().fluid->u) EXPECT_TRUE(std::isfinite(norm(u))) << mask;
  }
}

}  // namespace
}  // namespace bedshear
