// bedshear gci: the Grid Convergence Index of three solutions on three meshes (analysis/Gci.hpp),
// for a user's own mesh study and for the scripts' pages, so that there is one implementation.
#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "analysis/Gci.hpp"
#include "app/Commands.hpp"
#include "app/JsonText.hpp"
#include "common/Error.hpp"

namespace bedshear::app {

int gci(const GciArgs& args) {
  if (args.h.size() != 3 || args.phi.size() != 3)
    throw InputError(args.h.size() != 3 ? "--h" : "--phi", "needs three values",
                     "give the fine, middle and coarse mesh's values, e.g. --h 1e-3 2e-3 4e-3");
  for (int k = 0; k < 3; ++k) {
    if (!(std::isfinite(args.h[k]) && args.h[k] > 0))
      throw InputError("--h", fmt::format("cell size {} is not a positive number", args.h[k]),
                       "give representative cell sizes (V/N)^(1/dim) > 0, fine to coarse");
    if (!std::isfinite(args.phi[k]))
      throw InputError("--phi", fmt::format("value {} is not finite", args.phi[k]),
                       "give the quantity's value on each of the three meshes");
  }
  if (!(args.h[0] < args.h[1] && args.h[1] < args.h[2]))
    throw InputError(
        "--h", fmt::format("cell sizes {}, {}, {} do not grow", args.h[0], args.h[1], args.h[2]),
        "list them fine to coarse (h1 < h2 < h3), with --phi in the same order");
  if (!(args.safety_factor > 0))
    throw InputError("--safety-factor", fmt::format("{} is not positive", args.safety_factor),
                     "use 1.25 for three meshes (Celik et al. 2008)");
  GciOptions opt;
  opt.safety_factor = args.safety_factor;
  const GciResult r = bedshear::gci(args.h.data(), args.phi.data(), opt);
  if (args.json) {
    std::cout << fmt::format(
        "{{\"status\": \"{}\", \"p\": {:.17g}, \"phi_ext\": {:.17g}, \"e_a21\": {:.17g}, "
        "\"e_ext21\": {:.17g}, \"gci_fine\": {:.17g}, \"gci_coarse\": {:.17g}, "
        "\"asymptotic\": {:.17g}, \"message\": \"{}\"}}\n",
        to_string(r.status), r.p, r.phi_ext, r.e_a21, r.e_ext21, r.gci_fine, r.gci_coarse,
        r.asymptotic, json_escaped(r.message));
    return 0;
  }
  std::cout << fmt::format("status: {}\n", to_string(r.status));
  if (r.status == GciStatus::Monotone || r.status == GciStatus::Oscillatory)
    std::cout << fmt::format(
        "apparent order p = {:.4g}\nextrapolated value = {:.6g}\nrelative change of the two "
        "finest e_a21 = {:.4g} %\nGCI fine = {:.4g} %, GCI coarse = {:.4g} %\nasymptotic "
        "ratio GCI32 / (r21^p GCI21) = {:.4g} (near 1 in the asymptotic range)\n",
        r.p, r.phi_ext, 100 * r.e_a21, 100 * r.gci_fine, 100 * r.gci_coarse, r.asymptotic);
  else
    std::cout << r.message << "\n";
  return 0;
}

}  // namespace bedshear::app
