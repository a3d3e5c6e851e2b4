// The integrator contract: its time average is the one it applied, y(t + dt) - y(t) =
// dt (J mean + sum_k w_k c(t_k)), to round-off, for every method and mode; euler refuses
// adaptive steps with an error naming the key.
#include <gtest/gtest.h>

#include <cmath>

#include "common/Error.hpp"
#include "fluid/TimeIntegrator.hpp"

namespace bedshear {
namespace {

// y' = -lambda_i y_i + c_i(t) (implicit), optionally - mu y (explicit, whose weights b^E may
// differ: it is left out of the identity by making it zero in the checked component).
struct Linear : SplitOde {
  bool ex;
  explicit Linear(bool e) : ex(e) {}
  static constexpr double lam[2] = {50, 4000};
  std::size_t size() const override { return 2; }
  bool has_explicit() const override { return ex; }
  void explicit_rhs(double, const double*, double* f) override { f[0] = f[1] = 0; }
  void implicit_rhs(double t, const double* y, double* f) override {
    f[0] = -lam[0] * y[0] + std::cos(30 * t);
    f[1] = -lam[1] * y[1] + 1;
  }
  void jacobian_times(const double* v, double* jv) override {
    for (int i = 0; i < 2; ++i) jv[i] = -lam[i] * v[i];
  }
  void setup_preconditioner(double) override {}
  void preconditioner_solve(const double* r, double* z, double g) override {
    for (int i = 0; i < 2; ++i) z[i] = r[i] / (1 + g * lam[i]);
  }
};

void check_mean(Method m, bool adaptive, bool ex) {
  Linear ode(ex);
  IntegratorSettings s;
  s.method = m;
  s.adaptive = adaptive;
  s.rtol = 1e-7;
  s.atol = 1e-10;
  auto integ = make_arkode_integrator(ode, s);
  double y[2] = {1, -1}, mean[2];
  const double dt = 0.01;
  for (int n = 0; n < 10; ++n) {
    const double t = n * dt, y0[2] = {y[0], y[1]};
    integ->advance(t, dt, y, mean);
    double wsum = 0, c0 = 0;
    for (const auto& q : integ->quadrature()) wsum += q.w, c0 += q.w * std::cos(30 * q.t);
    EXPECT_NEAR(wsum, 1.0, 1e-13);
    EXPECT_NEAR(y[0] - y0[0], dt * (-Linear::lam[0] * mean[0] + c0), 1e-15) << "step " << n;
    EXPECT_NEAR(y[1] - y0[1], dt * (-Linear::lam[1] * mean[1] + 1), 1e-14) << "step " << n;
  }
  EXPECT_GT(integ->stats().steps, adaptive ? 10 : 9);
}

TEST(FluidIntegrator, MeanIsTheAverageItAppliedArk324Fixed) {
  check_mean(Method::ark324, false, false);
  check_mean(Method::ark324, false, true);
}
TEST(FluidIntegrator, MeanIsTheAverageItAppliedArk324Adaptive) {
  check_mean(Method::ark324, true, false);
  check_mean(Method::ark324, true, true);
}
TEST(FluidIntegrator, MeanIsTheAverageItAppliedEuler) {
  check_mean(Method::euler, false, false);
  check_mean(Method::euler, false, true);
}

// response(lambda) is what the integrator did to dy/dt = -lambda y + 1 from y = 0: component 1
// of Linear is exactly that problem, integrated for real; lambda = 0 has the exact answer
// y(dt) = dt, and the mean of y = t is dt/2 for a quadrature of order 2 or more (ark324) and
// (dt + h)/2 for backward Euler's right-end rule over steps h.
void check_response(Method m, bool adaptive, double fixed_step) {
  Linear ode(false);
  IntegratorSettings s;
  s.method = m;
  s.adaptive = adaptive;
  s.fixed_step = fixed_step;
  auto integ = make_arkode_integrator(ode, s);
  const double dt = 0.01;
  double y[2] = {0, 0}, mean[2];
  integ->advance(0, dt, y, mean);
  const TimeIntegrator::Response r = integ->response(Linear::lam[1]);
  EXPECT_NEAR(r.end, y[1], 1e-15);
  EXPECT_NEAR(r.mean, mean[1], 1e-15);
  const TimeIntegrator::Response clear = integ->response(0);
  EXPECT_NEAR(clear.end, dt, 1e-16);
  const double h = fixed_step > 0 ? fixed_step : dt;
  EXPECT_NEAR(clear.mean, m == Method::euler ? (dt + h) / 2 : dt / 2, 1e-16);
  // The batch over many rates (the projection's faces) gives each rate's bits.
  const std::vector<double> rates{0, Linear::lam[1], 1e-3, 37.5, 1e4, 2.5e6};
  std::vector<double> end(rates.size()), avg(rates.size());
  integ->responses(rates.data(), rates.size(), end.data(), avg.data());
  for (std::size_t f = 0; f < rates.size(); ++f) {
    const TimeIntegrator::Response one = integ->response(rates[f]);
    EXPECT_EQ(end[f], one.end) << rates[f];
    EXPECT_EQ(avg[f], one.mean) << rates[f];
  }
}

TEST(FluidIntegrator, ResponseIsWhatTheIntegratorDidToAConstantForce) {
  check_response(Method::ark324, false, 0);
  check_response(Method::ark324, false, 0.0025);
  check_response(Method::ark324, true, 0);
  check_response(Method::euler, false, 0);
  check_response(Method::euler, false, 0.001);
}

TEST(FluidIntegrator, EulerIsBackwardEulerForTheImplicitPart) {
  Linear ode(false);
  IntegratorSettings s;
  s.method = Method::euler;
  auto integ = make_arkode_integrator(ode, s);
  double y[2] = {1, -1};
  integ->advance(0, 0.1, y);
  EXPECT_NEAR(y[0], (1 + 0.1 * std::cos(3.0)) / (1 + 0.1 * Linear::lam[0]), 1e-12);
  EXPECT_NEAR(y[1], (-1 + 0.1) / (1 + 0.1 * Linear::lam[1]), 1e-12);
}

TEST(FluidIntegrator, EulerRefusesAdaptiveStepsNamingTheKey) {
  Linear ode(false);
  IntegratorSettings s;
  s.method = Method::euler;
  s.adaptive = true;
  try {
    make_arkode_integrator(ode, s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fluid.method"), std::string::npos);
  }
}

}  // namespace
}  // namespace bedshear
