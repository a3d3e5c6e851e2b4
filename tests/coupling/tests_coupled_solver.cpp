// Hard cases with the real fluid solver: a bed at packing 0.64 sheared at the paper's CFD step
// (1e-4 s, 100 DEM steps of 1e-6 s) in cells half a grain wide, and a grain of half the liquid's
// density rising with virtual mass and two-way coupling.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/Drag.hpp"
#include "coupling/PressureGradientForce.hpp"
#include "coupling/VirtualMass.hpp"
#include "coupling/ViscousForce.hpp"
#include "coupling/VoidFraction.hpp"
#include "dem/Gravity.hpp"
#include "fluid/FluidEffect.hpp"
#include "sim/MakeEffect.hpp"
#include "sim/Simulation.hpp"
#include "tests/coupling/TestGrains.hpp"

namespace bedshear {
namespace {

void box(System& sys, const Vec3& size, double lid) {
  sys.domain.lo = {0, 0, 0};
  sys.domain.hi = size;
  sys.domain.periodic[0] = sys.domain.periodic[1] = true;
  sys.domain.periodic[2] = false;
  sys.domain.lid = lid != 0;
  sys.domain.lid_schedule.t = {0.0};
  sys.domain.lid_schedule.u = {lid};
}

void sheared_dense_bed(const std::string& kernel) {
  System sys;
  const double lid = 0.1;
  box(sys, {0.008, 0.008, 0.012}, lid);
  Grid g = Grid::box({0, 0, 0}, {0.008, 0.008, 0.012}, 8, 8, 12);
  sys.grains = test::lattice_grains(g, 0.002, 0.64, 0.0, 0.008);
  sys.clock.dt = 1e-6;
  sys.clock.coupling_interval = 100;
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(make_effect<FluidEffect>(sys, {{"cells", std::vector<double>{8, 8, 12}}}));
  effects.push_back(make_effect<VoidFraction>(sys, {{"kernel", kernel}}));
  effects.push_back(make_effect<Drag>(sys));
  effects.push_back(make_effect<PressureGradientForce>(sys));
  effects.push_back(make_effect<ViscousForce>(sys));
  effects.push_back(make_effect<VirtualMass>(sys));
  Simulation sim(std::move(sys), std::move(effects));
  for (int s = 0; s < 20; ++s) {
    sim.step();
    for (double a : sim.system().fluid->alpha) ASSERT_GE(a, 0.3 - 1e-12);
    for (const auto& v : sim.system().grains.velocity) {
      ASSERT_TRUE(std::isfinite(norm(v)));
      ASSERT_LT(norm(v), 1.1 * lid);  // nothing outruns the lid
    }
    for (const auto& u : sim.system().fluid->u) ASSERT_LT(norm(u), 1.1 * lid);
  }
}

TEST(CoupledSolver, DenseBedShearedAtThePapersStepDivided) {
  sheared_dense_bed("divided");
}
TEST(CoupledSolver, DenseBedShearedAtThePapersStepGaussian) {
  sheared_dense_bed("gaussian");
}

TEST(CoupledSolver, LightGrainRisesTwoWayWithVirtualMass) {
  System sys;
  box(sys, {0.012, 0.012, 0.024}, 0);
  const double d = 0.003, rho_f = 931, rho_p = 0.5 * rho_f;
  sys.grains.add(0, {0.006, 0.006, 0.008}, d, rho_p, 0);
  sys.clock.dt = 1e-6;
  sys.clock.coupling_interval = 100;
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(make_effect<Gravity>(sys));
  effects.push_back(make_effect<FluidEffect>(sys, {{"cells", std::vector<double>{8, 8, 16}}}));
  effects.push_back(make_effect<VoidFraction>(sys, {{"kernel", std::string("gaussian")}}));
  effects.push_back(make_effect<Drag>(sys));
  effects.push_back(make_effect<PressureGradientForce>(sys));
  effects.push_back(make_effect<ViscousForce>(sys));
  effects.push_back(make_effect<VirtualMass>(sys));
  Simulation sim(std::move(sys), std::move(effects));
  // Stokes terminal rise speed; two-way coupling lets the liquid follow, so allow some more.
  const double vt = (rho_f - rho_p) * 9.81 * d * d / (18 * 0.651);
  for (int s = 0; s < 60; ++s) {
    sim.step();
    const double v = sim.system().grains.velocity[0].z;
    ASSERT_TRUE(std::isfinite(v));
    ASSERT_LT(std::abs(v), 2 * vt);
  }
  EXPECT_GT(sim.system().grains.velocity[0].z, 0.5 * vt);  // it does rise
}

}  // namespace
}  // namespace bedshear
