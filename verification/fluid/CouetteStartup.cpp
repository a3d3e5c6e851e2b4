// Start-up plane Couette flow against its series, and against the exact solution of the
// semi-discrete equations (eigen-decomposition of the discrete operator) so that the time
// integration error is measured alone: error against time for several fixed steps and adaptive
// tolerances, the wall time of each, and the observed temporal order of the fixed steps.
#include <Eigen/Eigenvalues>
#include <cmath>

#include "fluid/VansSolver.hpp"
#include "verification/Report.hpp"
#include "verification/Timer.hpp"
#include "verification/fluid/FlowSeries.hpp"

namespace bedshear::verify {

namespace {
constexpr double H = 0.03, U = 0.106, mu = 0.651, rho = 931, nu = mu / rho;
constexpr int nz = 64;

Grid grid() {
  return Grid::box({0, 0, 0}, {0.01, 0.01, H}, 1, 1, nz, 1.0, true);
}

// Exact semi-discrete x-velocity of the u unknowns at time t (start from rest).
struct SemiDiscrete {
  Eigen::VectorXd steady, lambda, coef;
  Eigen::MatrixXd phi;
  explicit SemiDiscrete(const MacOperators& ops) {
    const Eigen::Index n = ops.length(0);
    const Eigen::MatrixXd K = Eigen::MatrixXd(ops.K).topLeftCorner(n, n);
    const Eigen::VectorXd V = ops.volume.head(n);
    steady = K.ldlt().solve(U * ops.lid_K.head(n));
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K,
                                                                 Eigen::MatrixXd(V.asDiagonal()));
    lambda = es.eigenvalues();
    phi = es.eigenvectors();  // phi^T V phi = I
    coef = phi.transpose() * V.asDiagonal() * (-steady);
  }
  Eigen::VectorXd at(double t) const {
    return steady + phi * (coef.array() * (-nu * t * lambda.array()).exp()).matrix();
  }
};

struct Setting {
  std::string name;
  bool adaptive;
  double value;  // dt or rtol
  Method method = Method::ark324;
};
}  // namespace

CaseResult couette_startup(const Options& opt) {
  Timer timer;
  CaseResult r;
  r.name = "couette_startup";
  r.summary =
      "Start-up Couette flow, H = 30 mm, U = 106 mm/s, paper's liquid, 64 cells in z: "
      "error against the series and against the exact semi-discrete solution (time "
      "error alone) at several times, for fixed steps and adaptive tolerances of ark324, and "
      "fixed steps of the first-order euler method: what each digit costs.";
  const double times[] = {0.01, 0.05, 0.1, 0.4};
  const double t_end = times[3];
  const Grid g = grid();
  const MacOperators ops(g);
  const SemiDiscrete ref(ops);
  std::vector<Setting> set;
  const std::vector<int> nsteps =
      opt.quick ? std::vector<int>{10, 20, 40} : std::vector<int>{10, 20, 40, 80, 160, 320};
  for (int n : nsteps)
    set.push_back({"fixed dt = 0.01/" + std::to_string(n / 10) + " s", false, 0.01 / (n / 10)});
  for (int n : nsteps)
    set.push_back({"euler dt = 0.01/" + std::to_string(n / 10) + " s", false, 0.01 / (n / 10),
                   Method::euler});
  const std::vector<double> rtols = opt.quick ? std::vector<double>{1e-3, 1e-5}
                                              : std::vector<double>{1e-3, 1e-4, 1e-5, 1e-6, 1e-7};
  for (double rt : rtols) {
    char b[32];
    std::snprintf(b, sizeof b, "adaptive rtol = %.0e", rt);
    set.push_back({b, true, rt});
  }

  Table te("Max time error / U (vs exact semi-discrete solution) against time",
           {"setting", "t = 0.01 s", "t = 0.05 s", "t = 0.1 s", "t = 0.4 s"});
  Table tc("Accuracy and cost at t = 0.4 s", {"setting", "time error / U", "error vs series / U",
                                              "steps", "linear iters", "wall [s]", "order"});
  double prev_err = 0;
  std::vector<double> fixed_orders, euler_orders;
  Method prev_method = Method::ark324;
  for (const Setting& s : set) {
    if (s.method != prev_method) prev_err = 0;
    prev_method = s.method;
    VansSettings vs;
    vs.integrator.method = s.method;
    vs.integrator.adaptive = s.adaptive;
    vs.integrator.rtol = s.adaptive ? s.value : 1e-10;
    vs.integrator.atol = s.adaptive ? s.value * 1e-3 * U : 1e-16;
    if (!s.adaptive) vs.integrator.fixed_step = s.value;
    Timer tw;
    VansSolver solver(
        g, {rho, mu}, [](double) { return U; }, vs);
    std::vector<Cell> row{s.name};
    double t = 0, err = 0, err_series = 0;
    for (double tout : times) {
      solver.advance(t, tout - t);
      t = tout;
      const Eigen::VectorXd e = solver.velocity().head(ops.length(0)) - ref.at(t);
      err = e.cwiseAbs().maxCoeff() / U;
      row.push_back(err);
    }
    const double wall = tw.seconds();
    for (Eigen::Index f = 0; f < ops.length(0); ++f) {
      const double z = g.zc(ops.lay.where(0, static_cast<std::size_t>(f))[2]);
      err_series = std::max(
          err_series, std::abs(solver.velocity()[f] - couette_startup(z, t_end, U, H, nu)) / U);
    }
    te.add_row(row);
    Cell order = std::string("-");
    if (!s.adaptive && prev_err > 0) {
      const double p = std::log2(prev_err / err);
      order = p;
      (s.method == Method::euler ? euler_orders : fixed_orders).push_back(p);
    }
    prev_err = s.adaptive ? 0 : err;
    tc.add_row({s.name, err, err_series, static_cast<long long>(solver.stats().steps),
                static_cast<long long>(solver.stats().linear_iterations), wall, order});
    if (s.adaptive)
      r.checks.push_back({s.name + ": time error within 10 rtol", err, 0, 10 * s.value, false,
                          "exact semi-discrete solution"});
  }
  r.tables.push_back(te);
  r.tables.push_back(tc);
  // ARK3(2)4L[2]SA is third order; the impulsive start (a discontinuous lid) may reduce it.
  r.checks.push_back({"observed temporal order (finest pair of fixed steps)", fixed_orders.back(),
                      3.0, 0.5, false, "order of ARK3(2)4L[2]SA"});
  r.checks.push_back({"observed temporal order of euler (finest pair)", euler_orders.back(), 1.0,
                      0.2, false, "order of IMEX Euler"});
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
