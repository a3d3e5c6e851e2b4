#include "analysis/Gci.hpp"

#include <algorithm>
#include <cmath>

namespace bedshear {

double representative_size(double measure, double cells, int dim) {
  return std::pow(measure / cells, 1.0 / dim);
}

std::string to_string(GciStatus s) {
  switch (s) {
    case GciStatus::Monotone:
      return "monotone";
    case GciStatus::Oscillatory:
      return "oscillatory";
    case GciStatus::Divergent:
      return "not converging";
    case GciStatus::Exact:
      return "exact";
  }
  return "?";
}

GciResult gci(const double h[3], const double phi[3], const GciOptions& opt) {
  GciResult r;
  const double r21 = h[1] / h[0], r32 = h[2] / h[1];
  const double e21 = phi[1] - phi[0], e32 = phi[2] - phi[1];
  const double scale = std::max({std::abs(phi[0]), std::abs(phi[1]), std::abs(phi[2]), 1e-300});
  if (std::abs(e21) <= 1e-13 * scale && std::abs(e32) <= 1e-13 * scale) {
    r.status = GciStatus::Exact;
    r.phi_ext = phi[0];
    r.message = "solutions agree to round-off";
    return r;
  }
  const double ratio = e21 / e32;  // 0 < ratio < 1 for monotone convergence
  if (e32 == 0 || ratio >= 1 || !std::isfinite(ratio)) {
    r.status = GciStatus::Divergent;
    r.message = "differences do not shrink with the mesh (eps21/eps32 = " + std::to_string(ratio) +
                "): no converged value, so no GCI";
    return r;
  }
  const double s = ratio > 0 ? 1.0 : -1.0;
  double p = std::abs(std::log(std::abs(e32 / e21))) / std::log(r21);  // first guess: q = 0
  for (r.iterations = 1; r.iterations <= opt.max_iterations; ++r.iterations) {
    const double q = std::log((std::pow(r21, p) - s) / (std::pow(r32, p) - s));
    const double next = std::abs(std::log(std::abs(e32 / e21)) + q) / std::log(r21);
    const bool done = std::abs(next - p) < opt.tolerance * std::max(1.0, p);
    p = next;
    if (done) break;
  }
  r.p = p;
  const double rp = std::pow(r21, p);
  r.phi_ext = (rp * phi[0] - phi[1]) / (rp - 1);
  r.e_a21 = std::abs((phi[0] - phi[1]) / phi[0]);
  r.e_ext21 = std::abs((r.phi_ext - phi[0]) / r.phi_ext);
  r.gci_fine = opt.safety_factor * r.e_a21 / (rp - 1);
  const double e_a32 = std::abs((phi[1] - phi[2]) / phi[1]);
  r.gci_coarse = opt.safety_factor * e_a32 / (std::pow(r32, p) - 1);
  r.asymptotic = r.gci_coarse / (rp * r.gci_fine);
  if (p < opt.min_order) {
    r.status = GciStatus::Divergent;
    r.message = "apparent order " + std::to_string(p) + " is below " +
                std::to_string(opt.min_order) + ": the quantity is not converging, so no GCI";
    return r;
  }
  r.status = s > 0 ? GciStatus::Monotone : GciStatus::Oscillatory;
  return r;
}

}  // namespace bedshear
