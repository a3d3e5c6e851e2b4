#include "render/AmbientOcclusion.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace bedshear::render {

void neighbour_occlusion(std::vector<SphereInstance>& spheres) {
  if (spheres.empty()) return;
  double rmax = 0;
  for (const auto& s : spheres) rmax = std::max(rmax, s.radius);
  // Neighbours within 3 r_max of a centre matter; beyond, (r/d)^2 < 1/9 and they are hidden
  // behind nearer ones anyway.
  const double reach = 3 * rmax, cell = reach;
  auto key = [&](const Vec3& p) {
    const auto i = static_cast<long long>(std::floor(p.x / cell));
    const auto j = static_cast<long long>(std::floor(p.y / cell));
    const auto k = static_cast<long long>(std::floor(p.z / cell));
    return (i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL);
  };
  std::unordered_map<long long, std::vector<std::size_t>> grid;
  for (std::size_t a = 0; a < spheres.size(); ++a) grid[key(spheres[a].centre)].push_back(a);
  for (std::size_t a = 0; a < spheres.size(); ++a) {
    SphereInstance& s = spheres[a];
    Vec3 dir{};
    double sum = 0;
    long long seen[27];
    int n_seen = 0;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const long long kq = key(s.centre + Vec3{dx * cell, dy * cell, dz * cell});
          if (std::find(seen, seen + n_seen, kq) != seen + n_seen) continue;  // hash collision
          seen[n_seen++] = kq;
          auto it = grid.find(kq);
          if (it == grid.end()) continue;
          for (std::size_t b : it->second) {
            if (b == a) continue;
            const Vec3 d = spheres[b].centre - s.centre;
            const double dist = norm(d);
            if (dist >= reach || dist <= 0) continue;
            const double w = std::min(0.25, std::pow(spheres[b].radius / dist, 2));
            dir += d * (w / dist);
            sum += w;
          }
        }
    s.occlusion_dir = dir;
    s.occlusion = sum;
  }
}

}  // namespace bedshear::render
