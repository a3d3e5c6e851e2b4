// Velocity Verlet is second order: on a harmonic oscillator x'' = -omega^2 x (exact solution
// x = A cos(omega t), v = -A omega sin(omega t)) the error at a fixed time falls as dt^2.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/System.hpp"
#include "sim/VelocityVerlet.hpp"

using namespace bedshear;

namespace {

constexpr double kOmega = 2 * std::numbers::pi;  // rad/s: period 1 s
constexpr double kA = 0.01;                      // m, amplitude about the box centre
constexpr double kEnd = 0.75;                    // s: mid-swing, where x and v are both non-zero

struct Errors {
  double x, v, v_estimate;
};

// One grain on a spring to the box centre, integrated to kEnd with `steps` steps; errors
// against the exact solution.
Errors oscillator(int steps) {
  System sys;
  sys.domain.periodic[0] = false;  // a closed box: no wrap
  const Vec3 c = 0.5 * (sys.domain.lo + sys.domain.hi);
  sys.grains.add(0, c + Vec3{kA, 0, 0}, 2e-3, 2500, 0);
  GrainSet& g = sys.grains;
  const double k = kOmega * kOmega * g.mass[0];
  sys.clock.dt = kEnd / steps;
  auto spring = [&] { g.force[0] = -k * (g.position[0] - c); };
  spring();
  for (int n = 0; n < steps; ++n) {
    verlet_first_half(sys);
    spring();
    verlet_second_half(sys);
  }
  const double x = kA * std::cos(kOmega * kEnd), v = -kA * kOmega * std::sin(kOmega * kEnd);
  // The full-step estimate set by the first half of the last step, at t = kEnd.
  return {std::abs(g.position[0].x - c.x - x), std::abs(g.velocity[0].x - v),
          std::abs(g.velocity_estimate[0].x - v)};
}

}  // namespace

TEST(VelocityVerlet, HarmonicOscillatorIsSecondOrder) {
  // Three steps halving dt; the observed order is the slope of log(error) against log(dt),
  // asserted 2 within 0.05 (the next term of the error is O(dt^4), far smaller here).
  const Errors e1 = oscillator(100), e2 = oscillator(200), e3 = oscillator(400);
  auto order = [](double a, double b) { return std::log2(a / b); };
  EXPECT_NEAR(order(e1.x, e2.x), 2.0, 0.05);
  EXPECT_NEAR(order(e2.x, e3.x), 2.0, 0.05);
  EXPECT_NEAR(order(e1.v, e2.v), 2.0, 0.05);
  EXPECT_NEAR(order(e2.v, e3.v), 2.0, 0.05);
  // Verlet's phase error at 100 steps per period: omega^3 dt^2 t / 24 = 4.4e-4 rad, so the error
  // is small in absolute terms too, not only converging.
  EXPECT_LT(e1.x, 1e-3 * kA);
}

TEST(VelocityVerlet, FullStepVelocityEstimateIsSecondOrder) {
  // v*(n+1) = v(n+1/2) + dt/2 a(n), the velocity damping forces see: second order as well.
  const Errors e1 = oscillator(100), e2 = oscillator(200), e3 = oscillator(400);
  EXPECT_NEAR(std::log2(e1.v_estimate / e2.v_estimate), 2.0, 0.1);
  EXPECT_NEAR(std::log2(e2.v_estimate / e3.v_estimate), 2.0, 0.1);
}
