// Cost of the liquid on the paper's 42 x 16 x 15 mesh (box 100 x 40 x 30 mm, lid 106 mm/s):
//   FixedStep              one step at the paper's 1e-4 s, ark324 (per-step cost, cf. icoFoam)
//   FixedStepEuler         the same with fluid.method = euler (first order, as icoFoam)
//   FixedStepWithExchange  ark324 with the exchange terms present (alpha = 1, no drag): the
//                          path coupled runs take, with the integrator's exact time average
//   SteadyAdaptive         from rest, time-accurate adaptive ARKODE, until the centre velocity
//                          is within 1e-6 U of steady (cf. icoFoam at 0.05 s, simpleFoam)
//   SteadyLargeSteps       from rest, fixed implicit steps of 1 s with convection, until within
//                          1e-6 U of steady
// bench/fluid/vs_openfoam.sh runs these beside OpenFOAM and prints the ratios.
#include <benchmark/benchmark.h>

#include <cmath>

#include "fluid/VansSolver.hpp"

namespace {
using namespace bedshear;
constexpr double U = 0.106;

Grid paper_grid() {
  return Grid::box({0, 0, 0}, {0.1, 0.04, 0.03}, 42, 16, 15);
}

double centre_u(const VansSolver& s, const Grid& g) {
  const Eigen::VectorXd u = s.centre_velocity(0);
  // Mean of the 2 cell centres either side of y = W/2 at z = H/2 (cell k = 7).
  return 0.5 * (u[static_cast<Eigen::Index>(g.index(0, 7, 7))] +
                u[static_cast<Eigen::Index>(g.index(0, 8, 7))]);
}

double steady_centre() {
  static const double v = [] {
    const Grid g = paper_grid();
    VansSettings st;
    st.integrator.rtol = 1e-8;
    st.integrator.atol = 1e-10 * U;
    st.convection = false;  // the duct flow has none; 100 s steps need its absence
    VansSolver s(
        g, {931, 0.651}, [](double) { return U; }, st);
    for (int n = 0; n < 10; ++n) s.advance(100.0 * n, 100.0);
    return centre_u(s, g);
  }();
  return v;
}

void fixed_step(benchmark::State& state, Method method, bool exchange) {
  const Grid g = paper_grid();
  VansSettings st;  // fixed: one ARKODE step per coupling step
  st.integrator.method = method;
  VansSolver s(
      g, {931, 0.651}, [](double) { return U; }, st);
  FluidField f;
  f.grid = g;
  f.allocate();
  const FluidField* ex = exchange ? &f : nullptr;
  double t = 0;
  for (int n = 0; n < 20; ++n, t += 1e-4) s.advance(t, 1e-4, ex);  // past the impulsive start
  for (auto _ : state) {
    s.advance(t, 1e-4, ex);
    t += 1e-4;
  }
  // The same counters in every benchmark (the CSV reporter needs them).
  state.counters["linear_iters_per_step"] =
      static_cast<double>(s.stats().linear_iterations) / static_cast<double>(s.stats().steps);
  state.counters["physical_time_s"] = t;
  state.counters["sundials_steps"] = static_cast<double>(s.stats().steps);
}
void FixedStep(benchmark::State& state) {
  fixed_step(state, Method::ark324, false);
}
void FixedStepEuler(benchmark::State& state) {
  fixed_step(state, Method::euler, false);
}
void FixedStepWithExchange(benchmark::State& state) {
  fixed_step(state, Method::ark324, true);
}
BENCHMARK(FixedStep)->Unit(benchmark::kMillisecond);
BENCHMARK(FixedStepEuler)->Unit(benchmark::kMillisecond);
BENCHMARK(FixedStepWithExchange)->Unit(benchmark::kMillisecond);

void to_steady(benchmark::State& state, bool adaptive, double outer, double rtol, bool convection) {
  const Grid g = paper_grid();
  const double target = steady_centre();
  double reached = 0;
  long steps = 0;
  for (auto _ : state) {
    VansSettings st;
    st.integrator.adaptive = adaptive;
    st.integrator.rtol = rtol;
    st.integrator.atol = 1e-3 * rtol * U;
    st.convection = convection;
    VansSolver s(
        g, {931, 0.651}, [](double) { return U; }, st);
    double t = 0;
    while (std::abs(centre_u(s, g) - target) > 1e-6 * U && t < 100) {
      s.advance(t, outer);
      t += outer;
    }
    reached = t;
    steps = s.stats().steps;
  }
  state.counters["linear_iters_per_step"] = 0;
  state.counters["physical_time_s"] = reached;
  state.counters["sundials_steps"] = static_cast<double>(steps);
}
void SteadyAdaptive(benchmark::State& state) {
  to_steady(state, true, 0.05, 1e-5, true);
}
// 1 s steps, 44 times the convective CFL limit of the explicit convection: stable here because
// the viscous damping of every mode the box holds is stronger (and the duct flow convects
// nothing).
void SteadyLargeSteps(benchmark::State& state) {
  to_steady(state, false, 1.0, 1e-8, true);
}
BENCHMARK(SteadyAdaptive)->Unit(benchmark::kMillisecond);
BENCHMARK(SteadyLargeSteps)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
