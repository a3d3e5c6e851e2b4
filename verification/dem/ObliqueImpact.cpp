// Oblique impacts of a sphere on a half-space wall in the sliding regime against rigid-body
// Coulomb theory (Maw, Barber & Fawcett 1976; Thornton et al. 2013): when tan(theta) > 7/2 mu (1+e)
// (theta from the normal) the sphere slides throughout, and
//   e_t = v_t,out / v_t,in = 1 - mu (1 + e) cot(theta),  omega_out = 5/2 mu (1 + e) v_n / R.
// Paper glass, mu = 0.6, 0.1 m/s normal speed; e = 1 and e = 0.5 (force clipped so that the
// friction impulse mu |F_n| integrates to mu (1 + e) m v_n exactly).
#include <cmath>
#include <string>
#include <vector>

#include "verification/Report.hpp"
#include "verification/Timer.hpp"
#include "verification/dem/Impact.hpp"
#include "verification/dem/Materials.hpp"

namespace bedshear::verify {

CaseResult oblique_impact(const Options& opt) {
  Timer timer;
  CaseResult r;
  r.name = "oblique_impact";
  r.summary =
      "Sliding oblique impacts on a wall: tangential restitution and spin against "
      "rigid-body Coulomb theory, tolerance 2 %.";
  Table t("Oblique impacts (sphere-wall, glass, mu = 0.6, v_n = 0.1 m/s, dt = 1e-7 s)",
          {"e", "tensile", "tan(theta)", "sliding threshold", "e_t", "e_t theory", "err [%]",
           "omega [rad/s]", "omega theory", "err [%]", "wall [s]"});
  struct Row {
    double e;
    std::string tensile;
    double tan_theta;
  };
  std::vector<Row> rows = {{1.0, "kept", 6.0}, {0.5, "clipped", 4.0}};
  if (!opt.quick)
    rows.insert(rows.end(), {{1.0, "kept", 10.0}, {0.9, "clipped", 6.0}, {0.5, "clipped", 8.0}});
  for (const Row& row : rows) {
    ImpactSetup s;
    s.wall = true;
    s.tensile = row.tensile;
    s.material = paper_glass(row.e);
    s.speed = 0.1;
    s.tangential = row.tan_theta * s.speed;
    s.dt = 1e-7;
    const ImpactResult a = run_impact(s);
    const double mu = s.material.friction;
    const double et = 1 - mu * (1 + row.e) / row.tan_theta;
    const double w = 2.5 * mu * (1 + row.e) * s.speed / (0.5 * s.diameter);
    t.add_row({row.e, row.tensile, row.tan_theta, 3.5 * mu * (1 + row.e), a.e_tangential, et,
               100 * (a.e_tangential - et) / et, a.spin, w, 100 * (a.spin - w) / w,
               a.wall_seconds});
    const std::string what =
        "e = " + std::to_string(row.e) + ", tan theta = " + std::to_string(row.tan_theta);
    r.checks.push_back({what + ": e_t", a.e_tangential, et, 0.02, true, "rigid-body Coulomb"});
    r.checks.push_back({what + ": spin", a.spin, w, 0.02, true, "rigid-body Coulomb"});
  }
  r.tables.push_back(t);
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
