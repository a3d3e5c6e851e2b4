#pragma once
// A structured box grid: uniform in x and y, uniform or stretched in z. Cells are numbered
// c = i + nx (j + ny k). Periodic in x (and optionally y); walls elsewhere.
#include <array>
#include <cstddef>
#include <vector>

#include "common/Vec3.hpp"

namespace bedshear {

struct Grid {
  int nx = 1, ny = 1, nz = 1;
  Vec3 lo{0, 0, 0}, hi{1, 1, 1};
  std::vector<double> zf;  // nz + 1 face heights, zf[0] = lo.z, zf[nz] = hi.z
  bool periodic_x = true;
  bool periodic_y = false;

  // Uniform grid; `stretch` > 1 makes cells grow geometrically from the bottom (ratio of
  // the top cell height to the bottom one), 1 gives uniform cells.
  static Grid box(const Vec3& lo, const Vec3& hi, int nx, int ny, int nz, double stretch = 1.0,
                  bool periodic_y = false);

  std::size_t cells() const { return static_cast<std::size_t>(nx) * ny * nz; }
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(nx) * (j + static_cast<std::size_t>(ny) * k);
  }
  double dx() const { return (hi.x - lo.x) / nx; }
  double dy() const { return (hi.y - lo.y) / ny; }
  double dz(int k) const { return zf[k + 1] - zf[k]; }
  double zc(int k) const { return 0.5 * (zf[k] + zf[k + 1]); }
  double volume(int k) const { return dx() * dy() * dz(k); }
  Vec3 centre(int i, int j, int k) const {
    return {lo.x + (i + 0.5) * dx(), lo.y + (j + 0.5) * dy(), zc(k)};
  }
  // Cell holding x (clamped to the box), as {i, j, k}.
  std::array<int, 3> locate(const Vec3& x) const;
};

}  // namespace bedshear
