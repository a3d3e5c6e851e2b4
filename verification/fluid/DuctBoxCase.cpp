// The paper's box (100 x 40 x 30 mm, lid 106 mm/s, the paper's liquid) as a lid-driven duct,
// against the duct series on four or more meshes including 42 x 16 x 15. The flow does not vary
// in x, so the study uses one cell in x; the 42 x 16 x 15 mesh itself is run once to show it
// gives the same answer. The lid corners are singular: L2 is first order, the lid force grows.
#include <cmath>

#include "verification/Report.hpp"
#include "verification/Timer.hpp"
#include "verification/fluid/Duct.hpp"
#include "verification/fluid/FlowSeries.hpp"

namespace bedshear::verify {

// Meshes 16x15 * 2^l for l = first..last (one cell in x).
std::vector<DuctRun> duct_meshes(const DuctBox& b, int first, int last) {
  std::vector<DuctRun> runs;
  for (int l = first; l <= last; ++l) runs.push_back(solve_duct(b, 1, 16 << l, 15 << l));
  return runs;
}

CaseResult duct_box(const Options& opt) {
  Timer timer;
  const DuctBox b;
  CaseResult r;
  r.name = "duct_box";
  r.summary =
      "Steady lid-driven duct in the paper's box against the series: centre velocity, "
      "centre-line and L2 errors, flow rate, bottom-wall force (converging) and lid force "
      "(not converging: it grows like ln(1/h) at the singular lid corners).";
  const double uc = duct_velocity(b.W / 2, b.H / 2, b.U, b.W, b.H);
  const double Q = duct_flow_rate(b.U, b.W, b.H);
  const double Fb = duct_bottom_force(b.U, b.W, b.H, b.mu, b.L);
  const auto runs = duct_meshes(b, 0, opt.quick ? 2 : 3);
  Table t("Duct: errors against the series (one cell in x)",
          {"mesh", "centre err / U", "order", "centre-line err / U", "L2 err / U", "order",
           "flow rate rel. err", "order", "bottom force rel. err", "order", "lid force [N]",
           "max mass residual [1/s]", "wall [s]"});
  auto ord = [](double coarse, double fine) -> Cell {
    return coarse > 0 ? Cell(std::log2(coarse / fine)) : Cell(std::string("-"));
  };
  const DuctRun* prev = nullptr;
  for (const DuctRun& d : runs) {
    const double ec = std::abs(d.centre - uc) / b.U, eq = std::abs(d.flow_rate - Q) / Q,
                 ef = std::abs(d.bottom_force - Fb) / Fb;
    const double pc = prev ? std::abs(prev->centre - uc) / b.U : 0;
    const double pq = prev ? std::abs(prev->flow_rate - Q) / Q : 0;
    const double pf = prev ? std::abs(prev->bottom_force - Fb) / Fb : 0;
    t.add_row({"1x" + std::to_string(d.ny) + "x" + std::to_string(d.nz), ec, ord(pc, ec),
               d.centre_line, d.l2, ord(prev ? prev->l2 : 0, d.l2), eq, ord(pq, eq), ef,
               ord(pf, ef), d.lid_force, d.max_mass_residual, d.seconds});
    prev = &d;
  }
  const DuctRun full = solve_duct(b, 42, 16, 15);
  t.add_row({std::string("42x16x15"), std::abs(full.centre - uc) / b.U, std::string("-"),
             full.centre_line, full.l2, std::string("-"), std::abs(full.flow_rate - Q) / Q,
             std::string("-"), std::abs(full.bottom_force - Fb) / Fb, std::string("-"),
             full.lid_force, full.max_mass_residual, full.seconds});
  r.tables.push_back(t);
  Table s("Series values", {"quantity", "value"});
  s.add_row({std::string("u(W/2, H/2) [m/s]"), uc});
  s.add_row({std::string("flow rate [m^3/s]"), Q});
  s.add_row({std::string("bottom-wall force [N]"), Fb});
  r.tables.push_back(s);

  const DuctRun& f1 = runs[runs.size() - 1];
  const DuctRun& f2 = runs[runs.size() - 2];
  const double pl2 = std::log2(f2.l2 / f1.l2);
  const double pcen = std::log2(std::abs(f2.centre - uc) / std::abs(f1.centre - uc));
  const double pQ = std::log2(std::abs(f2.flow_rate - Q) / std::abs(f1.flow_rate - Q));
  const double pF = std::log2(std::abs(f2.bottom_force - Fb) / std::abs(f1.bottom_force - Fb));
  r.checks.push_back(
      {"L2 order (lid corners singular: first order)", pl2, 1.0, 0.3, false, "theory"});
  r.checks.push_back({"centre velocity order", pcen, 2.0, 0.3, false, "second-order scheme"});
  r.checks.push_back({"flow rate order", pQ, 2.0, 0.5, false, "second-order scheme"});
  r.checks.push_back({"bottom force order", pF, 2.0, 0.5, false, "second-order scheme"});
  // Both runs stop once a 100 s step changes the velocity by less than 1e-9 U: they agree to
  // that bound, not closer (the 42-cell run's Fourier solves round differently).
  r.checks.push_back(
      {"42x16x15 equals 1x16x15 (flow uniform in x), to the steady-state stop "
       "criterion 1e-9 U: centre [m/s]",
       full.centre, runs[0].centre, 1e-9 * b.U, false, "1x16x15 run"});
  r.checks.push_back({"lid force grows with refinement, no converged value (1 = yes)",
                      std::abs(f1.lid_force) > std::abs(f2.lid_force) ? 1.0 : 0.0, 1.0, 0, false,
                      "ln(1/h) corner singularity"});
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
