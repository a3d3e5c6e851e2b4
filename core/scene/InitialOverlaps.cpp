#include "scene/InitialOverlaps.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/Error.hpp"

namespace bedshear {

void check_initial_overlaps(const System& sys, bool contacts, bool walls,
                            const std::string& where) {
  const GrainSet& g = sys.grains;
  const Domain& d = sys.domain;
  const std::size_t n = g.size();
  const char* remedy =
      "move the grains apart (overlaps up to 10 % of the smaller radius are accepted), or "
      "generate them with count/solid_volume, which places them without overlap";
  if (walls)
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a) {
        if (d.periodic[a]) continue;
        const double gap = std::min(g.position[i][a] - d.lo[a], d.hi[a] - g.position[i][a]);
        if (g.radius[i] - gap > kMaxInitialOverlap * g.radius[i] * (1 + 1e-9))
          throw InputError(
              where,
              fmt::format("grain {} (radius {:g} m) overlaps the wall along {} by "
                          "{:.3g} of its radius",
                          g.id[i], g.radius[i], "xyz"[a], (g.radius[i] - gap) / g.radius[i]),
              remedy);
      }
  if (!contacts) return;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return g.position[a].z < g.position[b].z; });
  double r_max = 0;
  for (double r : g.radius) r_max = std::max(r_max, r);
  for (std::size_t p = 0; p < n; ++p) {
    const std::size_t i = order[p];
    for (std::size_t q = p + 1; q < n; ++q) {
      const std::size_t j = order[q];
      if (g.position[j].z - g.position[i].z >= g.radius[i] + r_max) break;
      const double dist = norm(d.separation(g.position[i], g.position[j]));
      const double overlap = g.radius[i] + g.radius[j] - dist;
      const double smaller = std::min(g.radius[i], g.radius[j]);
      if (dist == 0)
        throw InputError(where,
                         fmt::format("grains {} and {} are at the same centre", g.id[i], g.id[j]),
                         remedy);
      if (overlap > kMaxInitialOverlap * smaller * (1 + 1e-9))  // 10 % as written is accepted
        throw InputError(where,
                         fmt::format("grains {} and {} overlap by {:.3g} of the smaller radius",
                                     g.id[i], g.id[j], overlap / smaller),
                         remedy);
    }
  }
}

}  // namespace bedshear
