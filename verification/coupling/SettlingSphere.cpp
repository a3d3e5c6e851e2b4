// Settling sphere: one 3 mm glass grain released from rest in the paper's liquid.
//  1. One-way (the liquid stays at rest), Stokes drag, buoyancy through the solver's pressure
//     gradient, virtual mass C = 0.5: v(t) against v_t (1 - exp(-t/tau)),
//     v_t = (rho_p - rho_f) g d^2 / (18 mu), tau = (rho_p + C rho_f) d^2 / (18 mu).
//  2. One-way, Di Felice drag: the terminal velocity against the law's own finite-Re value
//     (K(v) v = (rho_p - rho_f) V g solved by bisection; Re_p = 0.05 here).
//  3. Two-way with void fraction, cell/grain 0.5-4, both kernels: how far the unresolved
//     coupling moves the terminal velocity (the grain sees its own wake and its own volume in
//     alpha), with wall times.
#include <cmath>
#include <string>

#include "verification/Report.hpp"
#include "verification/Timer.hpp"
#include "verification/coupling/SettlingRun.hpp"

namespace bedshear::verify {

using namespace settling;

CaseResult settling_sphere(const Options& opt) {
  Timer timer;
  CaseResult r;
  r.name = "settling_sphere";
  r.summary =
      "A 3 mm glass grain released from rest in the paper's liquid (rho_f = 931 kg/m^3, "
      "mu = 0.651 Pa s), DEM step 1e-6 s, 100 per fluid step. One-way: v(t) against the "
      "Stokes-plus-added-mass solution and the Di Felice terminal velocity against the law's own "
      "value. Two-way with a void fraction: the terminal velocity as the cells shrink towards the "
      "grain, which is where unresolved coupling stops being valid.";
  const double vt = (kRhoP - kRhoF) * kG * kD * kD / (18 * kMu);
  const double tau = (kRhoP + 0.5 * kRhoF) * kD * kD / (18 * kMu);

  // 1. Stokes plus added mass.
  {
    Settling s;
    s.t_end = 6 * tau;
    const SettlingResult run = settle(s);
    Table t("One-way, Stokes drag: v(t) against v_t (1 - exp(-t/tau)), v_t = " +
                std::to_string(vt * 1e3) + " mm/s, tau = " + std::to_string(tau * 1e3) + " ms",
            {"t [ms]", "v [mm/s]", "reference [mm/s]", "error [% of v_t]"});
    double max_err = 0;
    for (std::size_t k = 0; k < run.t.size(); ++k) {
      const double ref = vt * (1 - std::exp(-run.t[k] / tau));
      const double err = std::abs(run.v[k] - ref) / vt;
      max_err = std::max(max_err, err);
      if (k % 10 == 4 || k + 1 == run.t.size())
        t.add_row({run.t[k] * 1e3, run.v[k] * 1e3, ref * 1e3, 100 * err});
    }
    r.tables.push_back(t);
    r.checks.push_back({"max |v - v_ref| / v_t (Stokes + added mass)", max_err, 0, 0.01, false,
                        "Stokes drag with added mass, analytic"});
  }
  // 2. Di Felice terminal velocity.
  {
    Settling s;
    s.law = "difelice";
    s.t_end = 10 * tau;
    const SettlingResult run = settle(s);
    const double own = law_terminal_velocity("difelice", 1.0);
    const double re = kRhoF * own * kD / kMu;
    Table t("One-way, Di Felice drag: terminal velocity", {"quantity", "value"});
    t.add_row({std::string("simulated v(10 tau) [mm/s]"), run.v.back() * 1e3});
    t.add_row({std::string("law's own v_t [mm/s]"), own * 1e3});
    t.add_row({std::string("Re_p"), re});
    t.add_row({std::string("Stokes v_t [mm/s]"), vt * 1e3});
    r.tables.push_back(t);
    r.checks.push_back({"Di Felice terminal velocity", run.v.back(), own, 0.01, true,
                        "root of K(v) v = (rho_p - rho_f) V g"});
  }
  // 3. Two-way: error against cell size.
  {
    const std::vector<double> ratios =
        opt.quick ? std::vector<double>{1, 2, 4} : std::vector<double>{0.5, 1, 2, 4};
    const double own = law_terminal_velocity("difelice", 1.0);
    Table t("Two-way, Di Felice drag, t = 8 tau: terminal velocity against the cell size",
            {"kernel", "cell/grain", "cells", "alpha at grain", "liquid at grain / v_p",
             "v_p / v_t(law, alpha=1) - 1 [%]", "wall [s]"});
    for (const std::string kernel : {"divided", "gaussian"})
      for (double ratio : ratios) {
        Settling s;
        s.law = "difelice";
        s.two_way = true;
        s.kernel = kernel;
        s.cell_ratio = ratio;
        s.t_end = 8 * tau;
        const SettlingResult run = settle(s);
        t.add_row({kernel, ratio, static_cast<long long>(run.cells), run.alpha,
                   run.slip_fluid / run.v.back(), 100 * (run.v.back() / own - 1), run.wall});
        if (!std::isfinite(run.v.back()))
          r.checks.push_back({"two-way run finite (" + kernel + ")", 0, 1, 0, false, "-"});
      }
    r.tables.push_back(t);
  }
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
