#include "dem/ImpactSpeed.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/Error.hpp"

namespace bedshear {

void refuse_grains_faster_than(const GrainSet& g, double max_impact_speed,
                               const std::string& where) {
  std::size_t fastest = g.size();
  double top = max_impact_speed;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g.fixed[i] == GrainSet::kHeld) continue;  // held grains do not move
    const double v = std::sqrt(norm2(g.velocity[i]));
    if (v > top) {
      top = v;
      fastest = i;
    }
  }
  if (fastest == g.size()) return;
  throw InputError(where,
                   fmt::format("grain {} starts at {:.3g} m/s, above max_impact_speed = {:g} m/s, "
                               "the impact speed the refused time-step bound is computed for",
                               g.id[fastest], top, max_impact_speed),
                   fmt::format("raise max_impact_speed to {:.3g} m/s or more (the bound on dt "
                               "then tightens), or start the grains slower",
                               top));
}

}  // namespace bedshear
