#include "analysis/WindowEstimates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bedshear::analysis {

WindowEstimates estimate_window(const ZBins& bins, const WindowProfiles& p, const BedConstants& c,
                                const AnalysisOptions& o) {
  const double d = c.diameter, nan = std::numeric_limits<double>::quiet_NaN();
  WindowEstimates e;
  e.phi_sat = saturated_fraction(
      p.phi, std::max(1, static_cast<int>(std::lround(o.saturation_window / o.bin_width))));
  e.z_s = surface_height(bins, p.phi, e.phi_sat);
  const double bottom = c.floor + o.creep_from * d;
  e.kink =
      kink_height(bins, p.vx, bottom, std::isfinite(e.z_s) ? e.z_s : c.lid_height, o.kink_points);
  e.z_f = std::isfinite(e.kink.z)
              ? departure_height(bins, p.fluid_force, bottom, e.kink.z, o.force_threshold)
              : nan;
  // u_surf: <V_x> over the band about z_s, weighted by phi (the grains' volume there).
  double w = 0, wv = 0;
  for (int k = 0; k < bins.count && std::isfinite(e.z_s); ++k) {
    const auto kk = static_cast<std::size_t>(k);
    if (std::abs(bins.centre(k) - e.z_s) > 0.5 * o.surface_band * d) continue;
    if (!std::isfinite(p.vx[kk]) || !(p.phi[kk] > 0)) continue;
    w += p.phi[kk];
    wv += p.phi[kk] * p.vx[kk];
  }
  e.surface_velocity = w > 0 ? wv / w : nan;
  e.rheology = rheology(
      bins, p.phi, p.vx, p.shear_stress,
      {c.grain_density, c.fluid_density, c.viscosity, c.gravity, d, p.duration, o.contact_ratio});
  e.shields = shields_number({c.viscosity, c.grain_density, c.fluid_density, c.gravity, d,
                              p.lid_velocity, c.lid_height, e.z_s, e.surface_velocity});
  return e;
}

}  // namespace bedshear::analysis
