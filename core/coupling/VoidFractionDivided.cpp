#include "coupling/VoidFractionDivided.hpp"

#include <cmath>
#include <numbers>

namespace bedshear {

const std::vector<Vec3>& VoidFractionDivided::unit_offsets() {
  static const std::vector<Vec3> offsets = [] {
    std::vector<Vec3> o{{0, 0, 0}};
    const double pi = std::numbers::pi;
    for (const double r : {0.623926, 0.623926 + 0.293976}) {
      for (int a = 0; a < 4; ++a) {
        const double zeta = pi / 4 + a * pi / 2;
        for (int b = 0; b < 2; ++b) {
          const double theta = pi / 4 + b * pi / 2;
          o.push_back({r * std::sin(theta) * std::cos(zeta), r * std::sin(theta) * std::sin(zeta),
                       r * std::cos(theta)});
        }
      }
      for (int s = -1; s <= 1; s += 2) {
        o.push_back({r * s, 0, 0});
        o.push_back({0, r * s, 0});
        o.push_back({0, 0, r * s});
      }
    }
    return o;
  }();
  return offsets;
}

namespace {

// Wraps p into the grid along periodic axes; false if it lies outside through a wall.
bool inside(const Grid& grid, Vec3& p) {
  const bool periodic[3] = {grid.periodic_x, grid.periodic_y, false};
  for (int a = 0; a < 3; ++a) {
    const double lo = grid.lo[a], hi = grid.hi[a];
    if (periodic[a]) {
      const double L = hi - lo;
      p[a] -= L * std::floor((p[a] - lo) / L);
      if (p[a] >= hi) p[a] -= L;
    } else if (p[a] < lo || p[a] > hi) {
      return false;
    }
  }
  return true;
}

}  // namespace

void VoidFractionDivided::weights(const Grid& grid, const GrainSet& g, GrainWeights& out) const {
  const auto& offsets = unit_offsets();
  const double share = 1.0 / static_cast<double>(offsets.size());
  out.clear();
  std::vector<std::size_t> cells;
  std::vector<double> w;
  for (std::size_t i = 0; i < g.size(); ++i) {
    cells.clear();
    w.clear();
    const auto c0 = grid.locate(g.position[i]);
    const std::size_t centre = grid.index(c0[0], c0[1], c0[2]);
    for (const Vec3& o : offsets) {
      Vec3 p = g.position[i] + g.radius[i] * o;
      std::size_t c = centre;
      if (inside(grid, p)) {
        const auto ijk = grid.locate(p);
        c = grid.index(ijk[0], ijk[1], ijk[2]);
      }
      cells.push_back(c);
      w.push_back(share);
    }
    out.append(cells, w);
  }
}

}  // namespace bedshear
