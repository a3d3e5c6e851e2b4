#include "mesh/Grid.hpp"

#include <algorithm>
#include <cmath>

#include "common/CellIndex.hpp"

namespace bedshear {

Grid Grid::box(const Vec3& lo, const Vec3& hi, int nx, int ny, int nz, double stretch,
               bool periodic_y) {
  Grid g;
  g.nx = nx;
  g.ny = ny;
  g.nz = nz;
  g.lo = lo;
  g.hi = hi;
  g.periodic_y = periodic_y;
  g.zf.resize(static_cast<std::size_t>(nz) + 1);
  const double H = hi.z - lo.z;
  if (stretch == 1.0 || nz == 1) {
    for (int k = 0; k <= nz; ++k) g.zf[k] = lo.z + H * k / nz;
  } else {
    const double r = std::pow(stretch, 1.0 / (nz - 1));  // ratio of consecutive cells
    const double h0 = H * (r - 1) / (std::pow(r, nz) - 1);
    g.zf[0] = lo.z;
    double h = h0;
    for (int k = 1; k <= nz; ++k, h *= r) g.zf[k] = g.zf[k - 1] + h;
    g.zf[nz] = hi.z;
  }
  return g;
}

std::array<int, 3> Grid::locate(const Vec3& x) const {
  auto clampi = [](int v, int n) { return std::clamp(v, 0, n - 1); };
  const int i = clamped_cell((x.x - lo.x) / dx(), nx);
  const int j = clamped_cell((x.y - lo.y) / dy(), ny);
  const auto it = std::upper_bound(zf.begin(), zf.end(), x.z);
  const int k = clampi(static_cast<int>(it - zf.begin()) - 1, nz);
  return {i, j, k};
}

}  // namespace bedshear
