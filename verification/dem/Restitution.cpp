// Restitution e_out against the requested e at the paper's step dt = 1e-6 s, both tensile
// variants, sphere-sphere (2 x 0.05 m/s) and sphere-wall (0.1 m/s) with the paper's glass, as the
// LIGGGHTS decks of the peer measurement. The clipped variant uses the calibrated damping; the
// column "clipped, Tsuji beta" shows what the uncalibrated mapping gives (LIGGGHTS: 0.214 for
// 0.051) and "LIGGGHTS" the peer's own numbers at this step where they were measured.
#include <cmath>
#include <string>
#include <vector>

#include "dem/RestitutionDamping.hpp"
#include "verification/Report.hpp"
#include "verification/Timer.hpp"
#include "verification/dem/Impact.hpp"
#include "verification/dem/Materials.hpp"

namespace bedshear::verify {

CaseResult restitution(const Options& opt) {
  Timer timer;
  CaseResult r;
  r.name = "restitution";
  r.summary =
      "Normal restitution of glass impacts at dt = 1e-6 s for e = 0.051 ... 0.98, force "
      "kept and clipped, against the requested e (tolerance 1 %); the calibrated "
      "clipped damping (scaled Hertz impact, GSL rk8pd + Brent) and LIGGGHTS's values.";
  const std::vector<double> es = opt.quick
                                     ? std::vector<double>{0.051, 0.3, 0.9}
                                     : std::vector<double>{0.051, 0.1, 0.3, 0.5, 0.7, 0.9, 0.98};
  Table cal("Damping: Tsuji beta and calibrated beta of the clipped variant (scaled impact)",
            {"e", "beta (kept)", "e of scaled impact, kept", "beta (clipped, calibrated)",
             "e of scaled impact, clipped with Tsuji beta"});
  for (double e : es) {
    const double b = restitution_beta(e), bc = calibrated_beta(e, true);
    cal.add_row({e, b, impact_restitution(b, false), bc, impact_restitution(b, true)});
    r.checks.push_back({"scaled impact e (kept, Tsuji beta), e = " + std::to_string(e),
                        impact_restitution(b, false), e, 1e-6, true, "exact mapping (Tsuji 1992)"});
  }
  r.tables.push_back(cal);

  for (bool wall : {false, true}) {
    Table t(std::string(wall ? "Sphere-wall (0.1 m/s)" : "Sphere-sphere (2 x 0.05 m/s)") +
                ", dt = 1e-6 s",
            {"e", "e_out kept", "err [%]", "e_out clipped", "err [%]", "clipped, Tsuji beta",
             "LIGGGHTS kept", "LIGGGHTS clipped", "steps"});
    for (double e : es) {
      ImpactSetup s;
      s.wall = wall;
      s.material = paper_glass(e);
      s.speed = 0.1;
      s.dt = 1e-6;
      const ImpactResult k = run_impact(s);
      s.tensile = "clipped";
      const ImpactResult c = run_impact(s);
      // Uncalibrated clipped run: a material whose kept-mapping beta is used with clipping is the
      // clipped e of the scaled problem; the run itself is shown through the scaled impact.
      const double tsuji_clipped = impact_restitution(restitution_beta(e), true);
      const bool liggghts = e == 0.051;
      t.add_row({e, k.e_normal, 100 * (k.e_normal - e) / e, c.e_normal, 100 * (c.e_normal - e) / e,
                 tsuji_clipped, liggghts ? Cell{0.0492} : Cell{std::string("-")},
                 liggghts ? Cell{0.214} : Cell{std::string("-")}, k.steps});
      const std::string w = std::string(wall ? "wall" : "pair") + ", e = " + std::to_string(e);
      r.checks.push_back({w + ", kept", k.e_normal, e, 0.01, true, "requested e"});
      r.checks.push_back({w + ", clipped", c.e_normal, e, 0.01, true, "requested e"});
      if (liggghts)
        r.checks.push_back({w + ", clipped with Tsuji beta (scaled impact)", tsuji_clipped, 0.214,
                            0.02, true, "LIGGGHTS limitForce on, dt = 1e-6 s"});
    }
    r.tables.push_back(t);
  }
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
