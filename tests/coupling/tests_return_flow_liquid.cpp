// The implicit return flow along z: the grains take at once its drag, K (1 - alpha)/alpha on their
// drift, and its pressure, K (1 - alpha)/alpha^2; the drag's ledger hands the liquid the drag's
// reaction, and PressureGradientForce gives the liquid that drag back, so that the walls hold
// the whole answer (docs/coupling.md, "Backward Euler on a settled bed"). The liquid's impulse
// over the grains' pressure impulse is then a mean of alpha over the grains.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>

#include "coupling/CouplingState.hpp"
#include "tests/coupling/ReturnFlowScene.hpp"

namespace bedshear {
namespace {

struct Impulses {
  double grains = 0, liquid = 0;
  double share_lo = std::numeric_limits<double>::infinity(), share_hi = 0;
};

// Grains released from rest in a liquid at rest under its hydrostatic pressure, with no gravity
// on the grains: buoyancy alone lifts them, faster in each interval, so every grain drifts
// upwards and every grain's return-flow impulse has the same sign.
Impulses released_grains(const std::string& return_flow) {
  Simulation sim = test::grains_in_return_flow(true, return_flow, true);
  sim.initialise();
  Impulses r;
  // Each step opens with a fluid step, which fixes each grain's alpha; the bounds are taken from
  // the weights and alpha around each fluid step (the grains move by micrometres in a step,
  // while the mean over 120 grains lies far inside the bounds).
  auto bounds = [&r](System& s) {
    const GrainWeights& w = grain_weights(s);
    for (std::size_t i = 0; i < s.grains.size(); ++i) {
      const double ab = std::max(w.sample(i, s.fluid->alpha), kDensestPackingAlpha);
      r.share_lo = std::min(r.share_lo, ab);
      r.share_hi = std::max(r.share_hi, ab);
    }
  };
  for (int step = 0; step < 10; ++step) {
    bounds(sim.system());
    sim.step();
  }
  bounds(sim.system());
  std::map<std::string, double> out;
  sim.find("pressure_gradient")->probe(sim.system(), out);
  r.grains = out.at("pressure_gradient/return_impulse_z");
  r.liquid = out.at("pressure_gradient/liquid_impulse_z");
  return r;
}

TEST(ReturnFlowLiquid, TheLiquidGetsTheReturnFlowsDragBackAlongZ) {
  const Impulses r = released_grains("implicit");
  // The grains drifted up, so the answer pushed them down; the liquid is pushed the same way
  // (the opposite of the reaction the ledger gave it).
  ASSERT_LT(r.grains, 0);
  ASSERT_LT(r.liquid, 0);
  // Per grain K (1 - alpha)/alpha over K (1 - alpha)/alpha^2: a mean of each grain's alpha with
  // weights of one sign, between the smallest and the largest.
  const double ratio = r.liquid / r.grains;
  EXPECT_GE(ratio, r.share_lo);
  EXPECT_LE(ratio, r.share_hi);
  EXPECT_LT(r.share_lo, r.share_hi);  // the grains sit at different alpha: the test can tell
}

TEST(ReturnFlowLiquid, LaggedReturnFlowGivesNothing) {
  const Impulses r = released_grains("lagged");
  EXPECT_EQ(r.grains, 0.0);
  EXPECT_EQ(r.liquid, 0.0);
}

}  // namespace
}  // namespace bedshear
