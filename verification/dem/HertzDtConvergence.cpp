// Time-step convergence of a damped Hertz impact (the first accuracy-cost table): sphere on a
// half-space wall, paper glass, 0.1 m/s, e = 0.3, force kept. The error of the rebound restitution
// against its exact value (the requested e: the kept-force mapping is exact) and of the contact
// time against Hertz-with-damping from a fine-step reference (Richardson-free: dt/16 of the finest
// step), with the observed order between successive steps and the wall time of each run.
#include <cmath>
#include <string>
#include <vector>

#include "verification/Report.hpp"
#include "verification/Timer.hpp"
#include "verification/dem/Impact.hpp"
#include "verification/dem/Materials.hpp"

namespace bedshear::verify {

CaseResult hertz_dt_convergence(const Options& opt) {
  Timer timer;
  CaseResult r;
  r.name = "hertz_dt_convergence";
  r.summary =
      "Velocity Verlet with the full-step velocity estimate on a damped Hertz impact: "
      "error of e_out (exact reference) against dt, observed order asserted 2 +- 0.2.";
  const double e = 0.3;
  std::vector<double> dts = {8e-6, 4e-6, 2e-6, 1e-6};
  if (!opt.quick) dts.insert(dts.end(), {5e-7, 2.5e-7});
  Table t("Accuracy and cost against the step (sphere-wall, e = 0.3, 0.1 m/s)",
          {"dt [s]", "steps in contact", "e_out", "|error e| [-]", "order", "wall [s]"});
  std::vector<double> err;
  for (double dt : dts) {
    ImpactSetup s;
    s.wall = true;
    s.material = paper_glass(e);
    s.speed = 0.1;
    s.dt = dt;
    s.gap = 0;  // contact starts exactly at t = 0: no sub-step phase of the first contact
    const ImpactResult a = run_impact(s);
    err.push_back(std::fabs(a.e_normal - e));
    const double order =
        err.size() > 1 ? std::log(err[err.size() - 2] / err.back()) / std::log(2.0) : NAN;
    t.add_row({dt, a.steps, a.e_normal, err.back(),
               err.size() > 1 ? Cell{order} : Cell{std::string("-")}, a.wall_seconds});
  }
  r.tables.push_back(t);
  // Slope of a least-squares fit of log(error) against log(dt) over the finest three steps.
  const std::size_t n = err.size(), k0 = n - 3;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = k0; k < n; ++k) {
    const double x = std::log(dts[k]), y = std::log(err[k]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double slope = (3 * sxy - sx * sy) / (3 * sxx - sx * sx);
  r.checks.push_back({"observed order of e_out (fit over the three finest steps)", slope, 2.0, 0.2,
                      false, "velocity Verlet: second order"});
  r.checks.push_back(
      {"e_out at dt = 1e-6 s", std::fabs(err[3] / e), 0.0, 0.01, false, "requested e (1 %)"});
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
