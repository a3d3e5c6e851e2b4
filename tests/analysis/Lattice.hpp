#pragma once
// A simple cubic lattice of touching spheres built in memory: n x n columns periodic in x and
// y, `layers` layers from the floor, spacing a = 2 r, every nearest-neighbour pair in contact
// (periodic in x and y). Its solid fraction is pi/6 over a layer, its coordination 6 inside
// (5 in the bottom and top layers), and the grains move as a rigid shear v_x = rate z.
#include <cstdint>
#include <vector>

#include "io/Snapshot.hpp"

namespace bedshear::analysis::testing {

struct LatticeSpec {
  int n = 4, layers = 6;
  double radius = 1e-3;
  double rate = 10.0;    // 1/s: v_x = rate z
  int large_layers = 0;  // this many bottom layers are species 0 ("large"), the rest 1
  double height = 0;     // box height; 0: just above the top layer
};

inline Snapshot lattice(const LatticeSpec& L) {
  const double a = 2 * L.radius;
  Snapshot s;
  s.species_names = {"large", "small"};
  s.box_lo = {0, 0, 0};
  s.box_hi = {L.n * a, L.n * a, L.height > 0 ? L.height : L.layers * a};
  auto row = [&](int i, int j, int k) {
    return static_cast<std::int64_t>((k * L.n + j) * L.n + i);
  };
  auto& g = s.grains;
  for (int k = 0; k < L.layers; ++k)
    for (int j = 0; j < L.n; ++j)
      for (int i = 0; i < L.n; ++i) {
        const Vec3 x{(i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a};
        g.id.push_back(row(i, j, k));
        g.position.push_back(x);
        g.velocity.push_back({L.rate * x.z, 0, 0});
        g.omega.push_back({});
        g.radius.push_back(L.radius);
        g.species.push_back(k < L.large_layers ? 0 : 1);
      }
  auto& c = s.contacts;
  auto contact = [&](std::int64_t p, std::int64_t q, Vec3 point) {
    c.i.push_back(p);
    c.j.push_back(q);
    c.point.push_back(point);
    c.force_normal.push_back({});
    c.force_tangential.push_back({});
  };
  for (int k = 0; k < L.layers; ++k)
    for (int j = 0; j < L.n; ++j)
      for (int i = 0; i < L.n; ++i) {
        const Vec3 x = g.position[static_cast<std::size_t>(row(i, j, k))];
        contact(row(i, j, k), row((i + 1) % L.n, j, k), x + Vec3{L.radius, 0, 0});
        contact(row(i, j, k), row(i, (j + 1) % L.n, k), x + Vec3{0, L.radius, 0});
        if (k + 1 < L.layers) contact(row(i, j, k), row(i, j, k + 1), x + Vec3{0, 0, L.radius});
      }
  return s;
}

}  // namespace bedshear::analysis::testing
