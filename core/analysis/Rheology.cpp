#include "analysis/Rheology.hpp"

#include <cmath>
#include <limits>

namespace bedshear::analysis {

Rheology rheology(const ZBins& bins, const std::vector<double>& phi, const std::vector<double>& vx,
                  const std::vector<double>& shear_stress, const RheologyInputs& in) {
  const std::size_t n = vx.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Rheology r;
  r.shear_rate.assign(n, nan);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? k : k + 1;
    if (a == b) continue;
    r.shear_rate[k] = (vx[b] - vx[a]) / (bins.width * static_cast<double>(b - a));
  }
  r.strain.resize(n);
  for (std::size_t k = 0; k < n; ++k) r.strain[k] = r.shear_rate[k] * in.duration;

  const double weight = (in.grain_density - in.fluid_density) * in.gravity;
  r.confinement.assign(n, nan);
  double above = 0;  // integral of phi over the bins above k
  for (std::size_t k = n; k-- > 0;) {
    const double p = std::isfinite(phi[k]) ? phi[k] : 0.0;
    r.confinement[k] = weight * (in.contact_ratio * in.diameter + above + 0.5 * p * bins.width);
    above += p * bins.width;
  }
  r.viscous_number.resize(n);
  r.effective_viscosity.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    r.viscous_number[k] = in.viscosity * r.shear_rate[k] / r.confinement[k];
    r.effective_viscosity[k] = r.shear_rate[k] != 0 ? shear_stress[k] / r.shear_rate[k] : nan;
  }
  return r;
}

}  // namespace bedshear::analysis
