// GCI (Roache; Celik et al. 2008) of the duct study for the centre velocity, the flow rate and
// the bottom-wall force, with the true error from the series; the lid force has no converged
// value and the tool must say so.
#include <cmath>

#include "analysis/Gci.hpp"
#include "verification/Report.hpp"
#include "verification/Timer.hpp"
#include "verification/fluid/Duct.hpp"
#include "verification/fluid/FlowSeries.hpp"

namespace bedshear::verify {

std::vector<DuctRun> duct_meshes(const DuctBox& b, int first, int last);

CaseResult duct_gci(const Options& opt) {
  Timer timer;
  const DuctBox b;
  CaseResult r;
  r.name = "duct_gci";
  r.summary =
      "Grid convergence index on the duct meshes (refinement ratio 2, one cell in x): "
      "apparent order, extrapolated value, GCI_fine, asymptotic-range ratio, and whether "
      "GCI_fine brackets the true error of the finest mesh against the series.";
  // The probed centre (W/2, H/2) is a cell centre in z on 16x15 but a face on the finer meshes, so
  // 16x15 is not geometrically similar for that quantity: the checks use the finest triplet.
  const auto runs = duct_meshes(b, opt.quick ? 1 : 0, opt.quick ? 3 : 4);
  struct Q {
    std::string name;
    double exact;
    double DuctRun::*field;
  };
  const Q qs[] = {
      {"centre velocity [m/s]", duct_velocity(b.W / 2, b.H / 2, b.U, b.W, b.H), &DuctRun::centre},
      {"flow rate [m^3/s]", duct_flow_rate(b.U, b.W, b.H), &DuctRun::flow_rate},
      {"bottom-wall force [N]", duct_bottom_force(b.U, b.W, b.H, b.mu, b.L),
       &DuctRun::bottom_force},
      {"lid force [N]", NAN, &DuctRun::lid_force}};
  Table t("GCI on three meshes (fine, medium, coarse)",
          {"quantity", "meshes", "status", "p", "phi_fine", "phi_ext", "GCI_fine [%]",
           "asymptotic ratio", "true error [%]", "GCI brackets"});
  for (std::size_t start = runs.size() - 1; start >= 2; --start) {
    const DuctRun *f = &runs[start], *m = &runs[start - 1], *c = &runs[start - 2];
    const std::string meshes = std::to_string(f->ny) + "x" + std::to_string(f->nz) + ", " +
                               std::to_string(m->ny) + "x" + std::to_string(m->nz) + ", " +
                               std::to_string(c->ny) + "x" + std::to_string(c->nz);
    const double h[3] = {representative_size(b.W * b.H, f->ny * f->nz, 2),
                         representative_size(b.W * b.H, m->ny * m->nz, 2),
                         representative_size(b.W * b.H, c->ny * c->nz, 2)};
    for (const Q& q : qs) {
      const double phi[3] = {f->*q.field, m->*q.field, c->*q.field};
      const GciResult g = gci(h, phi);
      const bool converging = g.status == GciStatus::Monotone || g.status == GciStatus::Oscillatory;
      const double true_err =
          std::isnan(q.exact) ? NAN : std::abs(phi[0] - q.exact) / std::abs(phi[0]);
      if (!converging) {
        t.add_row({q.name, meshes, to_string(g.status) + ": " + g.message, std::string("-"), phi[0],
                   std::string("-"), std::string("not converging"), std::string("-"),
                   std::string("-"), std::string("-")});
      } else {
        t.add_row({q.name, meshes, to_string(g.status), g.p, phi[0], g.phi_ext, 100 * g.gci_fine,
                   g.asymptotic, 100 * true_err,
                   std::string(true_err <= g.gci_fine ? "yes" : "no")});
      }
      if (start == runs.size() - 1) {
        if (std::isnan(q.exact)) {
          r.checks.push_back({q.name + ": the tool reports no converged value (1 = yes)",
                              converging ? 0.0 : 1.0, 1.0, 0, false, "ln(1/h) lid singularity"});
        } else {
          r.checks.push_back(
              {q.name + ": apparent order", g.p, 2.0, 0.5, false, "second-order scheme"});
          r.checks.push_back({q.name + ": GCI_fine brackets the true error (1 = yes)",
                              true_err <= g.gci_fine ? 1.0 : 0.0, 1.0, 0, false, "duct series"});
          r.checks.push_back({q.name + ": asymptotic ratio", g.asymptotic, 1.0, 0.1, false,
                              "Celik et al. 2008 (near 1 in the asymptotic range)"});
        }
      }
    }
    if (start == 2) break;
  }
  r.tables.push_back(t);
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
