// Time-step convergence of Hertz impacts (the first accuracy-cost tables): a sphere on a
// half-space wall, paper glass, 0.1 m/s, force kept.
// - Elastic (e = 1): the force is smooth enough (delta^3/2) for velocity Verlet to keep its
//   second order; the error of the contact time against Hertz theory (t_c = 2.943275 delta_max / v,
//   start and end located by linear interpolation of the overlap) is asserted to converge at
//   2 +- 0.2. (e_out itself is no clean measure here: its error of 1e-6..1e-4 depends on where
//   the last contact step falls, not smoothly on dt.)
// - Damped (e = 0.3): the damping force grows like sqrt(delta) v from the first touch, so it is
//   not differentiable at the start and end of contact; the observed order is reported (it is
//   near 1), and e_out at the paper's dt = 1e-6 s is asserted within 1 % of the requested e
//   (the kept-force mapping is exact, so the requested e is the reference).
#include <cmath>
#include <string>
#include <vector>

#include "verification/Report.hpp"
#include "verification/Timer.hpp"
#include "verification/dem/Impact.hpp"
#include "verification/dem/Materials.hpp"

namespace bedshear::verify {

namespace {

struct Study {
  Table table;
  std::vector<double> dts, err;
};

Study contact_time_study(const std::vector<double>& dts) {
  Study s{
      Table("Elastic impact (sphere-wall, e = 1, 0.1 m/s): contact time against Hertz theory",
            {"dt [s]", "steps in contact", "t_c [s]", "|error t_c| / t_c", "order", "wall [s]"}),
      dts,
      {}};
  for (double dt : dts) {
    ImpactSetup in;
    in.wall = true;
    in.material = paper_glass(1.0);
    in.speed = 0.1;
    in.dt = dt;
    in.gap = 0;
    const ImpactResult a = run_impact(in);
    const double tc = hertz_reference(in).contact_time;
    s.err.push_back(std::fabs(a.contact_time - tc) / tc);
    const std::size_t n = s.err.size();
    const double order = n > 1 ? std::log(s.err[n - 2] / s.err.back()) / std::log(2.0) : NAN;
    s.table.add_row({dt, a.steps, a.contact_time, s.err.back(),
                     n > 1 ? Cell{order} : Cell{std::string("-")}, a.wall_seconds});
  }
  return s;
}

Study study(double e, const std::vector<double>& dts) {
  Study s{Table(e < 1 ? "Damped impact (sphere-wall, e = 0.3, 0.1 m/s): error and cost against dt"
                      : "Elastic impact (sphere-wall, e = 1, 0.1 m/s): error and cost against dt",
                {"dt [s]", "steps in contact", "e_out", "|error e| [-]", "order", "wall [s]"}),
          dts,
          {}};
  for (double dt : dts) {
    ImpactSetup in;
    in.wall = true;
    in.material = paper_glass(e);
    in.speed = 0.1;
    in.dt = dt;
    in.gap = 0;  // contact starts exactly at t = 0: no sub-step phase of the first contact
    const ImpactResult a = run_impact(in);
    s.err.push_back(std::fabs(a.e_normal - e));
    const std::size_t n = s.err.size();
    const double order = n > 1 ? std::log(s.err[n - 2] / s.err.back()) / std::log(2.0) : NAN;
    s.table.add_row({dt, a.steps, a.e_normal, s.err.back(),
                     n > 1 ? Cell{order} : Cell{std::string("-")}, a.wall_seconds});
  }
  return s;
}

// Slope of a least-squares fit of log(error) against log(dt) over the finest three steps.
double finest_slope(const Study& s) {
  const std::size_t n = s.err.size(), k0 = n - 3;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = k0; k < n; ++k) {
    const double x = std::log(s.dts[k]), y = std::log(s.err[k]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (3 * sxy - sx * sy) / (3 * sxx - sx * sx);
}

}  // namespace

CaseResult hertz_dt_convergence(const Options& opt) {
  Timer timer;
  CaseResult r;
  r.name = "hertz_dt_convergence";
  r.summary =
      "Velocity Verlet with the full-step velocity estimate on Hertz impacts: error against dt "
      "with the observed order and the wall time of each run. Elastic impact: contact time vs "
      "Hertz theory, second order asserted (2 +- 0.2). Damped impact: the sqrt(delta) damping is "
      "not differentiable "
      "at the start and end of contact, so its order is reported, not asserted; e_out at the "
      "paper's dt is asserted within 1 %.";
  std::vector<double> dts = {8e-6, 4e-6, 2e-6, 1e-6};
  if (!opt.quick) dts.insert(dts.end(), {5e-7, 2.5e-7});
  const Study elastic = contact_time_study(dts);
  const Study damped = study(0.3, dts);
  r.tables.push_back(elastic.table);
  r.tables.push_back(damped.table);
  r.checks.push_back({"observed order of t_c, elastic impact (fit over the three finest steps)",
                      finest_slope(elastic), 2.0, 0.2, false, "velocity Verlet: second order"});
  r.checks.push_back({"e_out error at dt = 1e-6 s, damped impact (relative)", damped.err[3] / 0.3,
                      0.0, 0.01, false, "requested e (1 %)"});
  Table orders("Observed orders (fit over the three finest steps)", {"impact", "order"});
  orders.add_row({std::string("elastic, e = 1"), finest_slope(elastic)});
  orders.add_row({std::string("damped, e = 0.3"), finest_slope(damped)});
  r.tables.push_back(orders);
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
