#pragma once
// A packed-ish bidisperse bed made in memory for render tests, the benchmark and the gallery:
// grains rain down one by one and rest at the lowest of a few random drop points (sequential
// deposition; looser than a settled bed, about 35 mm high for 10 000 grains), contacts are pairs
// closer than 1.17 (r_i + r_j) (about 25 000, a coordination near 5 as in a settled bed), and |F_n|
// is a hydrostatic load times an exponential factor (the exponential tail of granular force
// networks), so strong chains and weak contacts both appear. Deterministic for a given seed.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "io/Snapshot.hpp"

namespace bedshear::render::testing {

struct BedSpec {
  int grains = 10000;
  Vec3 box{0.100, 0.040, 0.040};  // m: the paper's footprint, taller (this packing is looser)
  double d_large = 3e-3, d_small = 2e-3;
  double large_fraction = 0.17;  // by number, as in the paper (~1 700 of 10 000)
  int tries = 24;
  double contact_reach = 1.17;  // pairs closer than this times r_i + r_j are "in contact"
  std::uint64_t seed = 7;
};

inline Snapshot synthetic_bed(const BedSpec& spec) {
  std::mt19937_64 rng(spec.seed);
  auto uni = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  Snapshot s;
  s.time = 12.5;
  s.step = 12500000;
  s.species_names = {"large", "small"};
  s.box_lo = {0, 0, 0};
  s.box_hi = spec.box;
  auto& g = s.grains;
  const double L = spec.box.x, W = spec.box.y;
  const double cell = spec.d_large;
  const int nx = std::max(1, static_cast<int>(L / cell)),
            ny = std::max(1, static_cast<int>(W / cell));
  std::vector<std::vector<std::size_t>> columns(static_cast<std::size_t>(nx * ny));
  auto col = [&](double x, double y) {
    int i = static_cast<int>(std::floor(x / L * nx)), j = static_cast<int>(y / W * ny);
    i = ((i % nx) + nx) % nx;
    j = std::clamp(j, 0, ny - 1);
    return static_cast<std::size_t>(j * nx + i);
  };
  auto dx_periodic = [&](double d) { return d - L * std::round(d / L); };
  for (int n = 0; n < spec.grains; ++n) {
    const bool large = uni() < spec.large_fraction;
    const double r = 0.5 * (large ? spec.d_large : spec.d_small) * (1 + 0.03 * (uni() - 0.5));
    double best_z = 1e300, bx = 0, by = 0;
    for (int t = 0; t < spec.tries; ++t) {
      const double x = uni() * L, y = r + uni() * (W - 2 * r);
      double z = r;
      const int ci = static_cast<int>(std::floor(x / L * nx)), cj = static_cast<int>(y / W * ny);
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int j = cj + dj;
          if (j < 0 || j >= ny) continue;
          const int i = (((ci + di) % nx) + nx) % nx;
          for (std::size_t k : columns[static_cast<std::size_t>(j * nx + i)]) {
            const double hx = dx_periodic(x - g.position[k].x), hy = y - g.position[k].y;
            const double reach = r + g.radius[k], h2 = hx * hx + hy * hy;
            if (h2 < reach * reach)
              z = std::max(z, g.position[k].z + std::sqrt(reach * reach - h2));
          }
        }
      if (z < best_z) {
        best_z = z;
        bx = x;
        by = y;
      }
    }
    g.id.push_back(n);
    g.position.push_back({bx, by, best_z});
    g.radius.push_back(r);
    g.species.push_back(large ? 0 : 1);
    g.velocity.push_back({});
    g.omega.push_back({});
    columns[col(bx, by)].push_back(static_cast<std::size_t>(n));
  }
  double z_top = 0;
  for (const auto& p : g.position) z_top = std::max(z_top, p.z);
  // Contacts: near pairs, found through the same columns.
  auto& c = s.contacts;
  std::exponential_distribution<double> expo(1.0);
  const double unit = 2500 * 9.81 * (4.0 / 3.0) * 3.14159 * std::pow(0.5 * spec.d_small, 3);
  for (std::size_t a = 0; a < g.position.size(); ++a) {
    const int ci = static_cast<int>(std::floor(g.position[a].x / L * nx)),
              cj = static_cast<int>(g.position[a].y / W * ny);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int j = cj + dj;
        if (j < 0 || j >= ny) continue;
        const int i = (((ci + di) % nx) + nx) % nx;
        for (std::size_t b : columns[static_cast<std::size_t>(j * nx + i)]) {
          if (b <= a) continue;
          Vec3 d = g.position[b] - g.position[a];
          d.x = dx_periodic(d.x);
          const double reach = spec.contact_reach * (g.radius[a] + g.radius[b]);
          if (norm2(d) > reach * reach) continue;
          const double load =
              unit * (1 + 8 * (z_top - 0.5 * (g.position[a].z + g.position[b].z)) / spec.d_large);
          const double f = load * expo(rng);
          c.i.push_back(static_cast<std::int64_t>(a));
          c.j.push_back(static_cast<std::int64_t>(b));
          c.point.push_back(g.position[a] + d * (g.radius[a] / (g.radius[a] + g.radius[b])));
          c.force_normal.push_back(d * (-f / norm(d)));
          c.force_tangential.push_back({});
        }
      }
  }
  return s;
}

}  // namespace bedshear::render::testing
