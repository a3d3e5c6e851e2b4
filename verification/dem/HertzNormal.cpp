// Normal impacts with e = 1 against Hertz theory (Johnson 1985, section 11.4): peak overlap
// d_max = (15 m* v^2 / (16 E* sqrt R*))^(2/5), peak force 4/3 E* sqrt(R*) d_max^(3/2), contact
// time 2.9432 d_max / v. Sphere-sphere and sphere-wall (half-space and rigid walls), for the
// paper's glass and for aluminium; the step is 1/2000 of the contact time.
#include <string>

#include "verification/Report.hpp"
#include "verification/Timer.hpp"
#include "verification/dem/Impact.hpp"
#include "verification/dem/Materials.hpp"

namespace bedshear::verify {

CaseResult hertz_normal(const Options&) {
  Timer timer;
  CaseResult r;
  r.name = "hertz_normal";
  r.summary =
      "Elastic (e = 1) normal impacts of 3 mm spheres at 0.1 m/s: peak overlap, peak "
      "force and contact time against Hertz theory, tolerance 0.5 %.";
  Table t("Hertz normal impacts (dt = t_c / 2000)",
          {"case", "material", "E* [Pa]", "d_max [m]", "err d_max [%]", "F_max [N]",
           "err F_max [%]", "t_c [s]", "err t_c [%]", "wall [s]"});
  struct Row {
    std::string label;
    bool wall;
    std::string conv;
  };
  const Row rows[] = {{"sphere-sphere", false, "half_space"},
                      {"sphere-wall half-space", true, "half_space"},
                      {"sphere-wall rigid", true, "rigid"}};
  for (const Material& m : {paper_glass(), aluminium()})
    for (const Row& row : rows) {
      ImpactSetup s;
      s.wall = row.wall;
      s.wall_convention = row.conv;
      s.material = m;
      s.speed = 0.1;
      const HertzReference h = hertz_reference(s);
      s.dt = h.contact_time / 2000;
      s.gap = 0.01 * h.overlap_max;
      const ImpactResult a = run_impact(s);
      auto pct = [](double x, double ref) { return 100 * (x - ref) / ref; };
      t.add_row({row.label, m.name, h.E_star, a.overlap_max, pct(a.overlap_max, h.overlap_max),
                 a.force_max, pct(a.force_max, h.force_max), a.contact_time,
                 pct(a.contact_time, h.contact_time), a.wall_seconds});
      const std::string w = row.label + ", " + m.name;
      r.checks.push_back(
          {w + ": peak overlap", a.overlap_max, h.overlap_max, 0.005, true, "Hertz"});
      r.checks.push_back({w + ": peak force", a.force_max, h.force_max, 0.005, true, "Hertz"});
      r.checks.push_back(
          {w + ": contact time", a.contact_time, h.contact_time, 0.005, true, "Hertz"});
    }
  r.tables.push_back(t);
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
