// The GCI tool against the worked example of Celik et al. (2008), Table 1 (phi = 6.063, 5.972,
// 5.863 on N = 18000, 8000, 4500 cells of a 2-D mesh): p = 1.53, phi_ext = 6.1685, GCI_fine = 2.2
// %.
#include "analysis/Gci.hpp"
#include "verification/Report.hpp"
#include "verification/Timer.hpp"

namespace bedshear::verify {

CaseResult gci_celik_example(const Options&) {
  Timer timer;
  const double h[3] = {representative_size(1.0, 18000, 2), representative_size(1.0, 8000, 2),
                       representative_size(1.0, 4500, 2)};
  const double phi[3] = {6.063, 5.972, 5.863};
  const GciResult g = gci(h, phi);

  CaseResult r;
  r.name = "gci_celik";
  r.summary =
      "Celik et al. (2008) worked example: apparent order, extrapolated value and GCI "
      "against the published numbers (given to 3 significant figures).";
  Table t("GCI of the worked example", {"quantity", "bedshear", "Celik et al."});
  t.add_row({std::string("apparent order p"), g.p, 1.53});
  t.add_row({std::string("phi_ext"), g.phi_ext, 6.1685});
  t.add_row({std::string("e_a21 [%]"), 100 * g.e_a21, 1.5});
  t.add_row({std::string("GCI_fine [%]"), 100 * g.gci_fine, 2.2});
  r.tables.push_back(t);
  // Tolerances: half a unit in the last published digit.
  r.checks.push_back({"apparent order", g.p, 1.53, 0.005, false, "Celik et al. 2008"});
  r.checks.push_back(
      {"extrapolated value", g.phi_ext, 6.1685, 0.00005, false, "Celik et al. 2008"});
  r.checks.push_back({"GCI_fine [%]", 100 * g.gci_fine, 2.2, 0.05, false, "Celik et al. 2008"});
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
