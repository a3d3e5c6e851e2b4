// Plane Couette flow (periodic x and y, bottom wall at rest, lid at U): the linear profile is an
// exact steady solution of the discrete equations on uniform and stretched grids, so starting
// from it the solver must keep it to round-off; and from rest, large implicit steps must reach it.
#include <cmath>

#include "fluid/VansSolver.hpp"
#include "verification/Report.hpp"
#include "verification/Timer.hpp"

namespace bedshear::verify {

namespace {
struct PlaneRun {
  double max_error = 0, force_error = 0, residual = 0, seconds = 0;
};

PlaneRun run(int nz, double stretch, bool from_rest, int steps, double dt) {
  const double H = 0.03, U = 0.106, mu = 0.651, rho = 931;
  const Grid g = Grid::box({0, 0, 0}, {0.01, 0.01, H}, 2, 2, nz, stretch, true);
  VansSettings s;
  s.integrator.rtol = 1e-10;
  s.integrator.atol = 1e-16;
  Timer timer;
  VansSolver solver(
      g, {rho, mu}, [U](double) { return U; }, s);
  const auto& L = solver.operators().lay;
  if (!from_rest)
    for (std::size_t f = L.offset[0]; f < L.offset[0] + L.block(0); ++f)
      solver.velocity()[static_cast<Eigen::Index>(f)] = U * g.zc(L.where(0, f)[2]) / H;
  PlaneRun r;
  for (int n = 0; n < steps; ++n) {
    solver.advance(n * dt, dt);
    r.residual = std::max(r.residual, solver.max_mass_residual());
  }
  r.seconds = timer.seconds();
  for (std::size_t f = 0; f < L.size; ++f) {
    const int a = f < L.offset[1] ? 0 : 1;
    const double exact = a == 0 ? U * g.zc(L.where(0, f)[2]) / H : 0.0;
    r.max_error = std::max(r.max_error,
                           std::abs(solver.velocity()[static_cast<Eigen::Index>(f)] - exact) / U);
  }
  const double F = mu * U / H * 0.01 * 0.01;
  r.force_error = std::abs(solver.bottom_force_x() - F) / F;
  return r;
}
}  // namespace

CaseResult couette_plane(const Options&) {
  Timer timer;
  CaseResult r;
  r.name = "couette_plane";
  r.summary =
      "Plane Couette flow, H = 30 mm, U = 106 mm/s, the paper's liquid, periodic x and y: "
      "the linear profile kept for 100 steps of 1e-4 s (uniform and stretched grids), "
      "and reached from rest by large implicit steps (100 s).";
  Table t("Plane Couette: error against the linear profile",
          {"grid", "start", "steps", "max |u - Uz/H| / U", "bottom force rel. error",
           "max mass residual [1/s]", "wall [s]"});
  struct Row {
    int nz;
    double stretch;
    bool rest;
    int steps;
    double dt;
  };
  const Row rows[] = {{15, 1, false, 100, 1e-4},
                      {15, 4, false, 100, 1e-4},
                      {60, 4, false, 100, 1e-4},
                      {15, 1, true, 10, 100},
                      {15, 4, true, 10, 100}};
  for (const Row& w : rows) {
    const PlaneRun p = run(w.nz, w.stretch, w.rest, w.steps, w.dt);
    const std::string grid =
        "2x2x" + std::to_string(w.nz) + (w.stretch != 1 ? " stretched x4" : " uniform");
    t.add_row({grid, std::string(w.rest ? "rest" : "linear"), static_cast<long long>(w.steps),
               p.max_error, p.force_error, p.residual, p.seconds});
    // Round-off: a few hundred ulps of U after the steps taken.
    r.checks.push_back({grid + (w.rest ? " from rest" : " kept") + ": max error / U", p.max_error,
                        0, 1e-13, false, "exact linear profile"});
    r.checks.push_back({grid + (w.rest ? " from rest" : " kept") + ": bottom force", p.force_error,
                        0, 1e-12, false, "mu U / H"});
  }
  r.tables.push_back(t);
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
