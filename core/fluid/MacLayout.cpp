#include "fluid/MacLayout.hpp"

namespace bedshear {

MacLayout::MacLayout(const Grid& g) : grid(g) {
  n = {g.nx, g.ny, g.nz};
  periodic = {true, g.periodic_y, false};
  const double lo[3] = {g.lo.x, g.lo.y, g.lo.z}, hi[3] = {g.hi.x, g.hi.y, g.hi.z};
  for (int d = 0; d < 3; ++d) {
    faces[d].resize(static_cast<std::size_t>(n[d]) + 1);
    for (int s = 0; s <= n[d]; ++s)
      faces[d][s] = d == 2 ? g.zf[s] : lo[d] + (hi[d] - lo[d]) * s / n[d];
    widths[d].resize(static_cast<std::size_t>(n[d]));
    for (int c = 0; c < n[d]; ++c) widths[d][c] = faces[d][c + 1] - faces[d][c];
  }
  std::size_t at = 0;
  for (int a = 0; a < 3; ++a) {
    dims[a] = n;
    if (!periodic[a]) dims[a][a] = n[a] - 1;  // interior faces only
    offset[a] = at;
    at += block(a);
  }
  size = at;
}

int MacLayout::wrap(int d, int c) const {
  if (!periodic[d]) return c;
  return ((c % n[d]) + n[d]) % n[d];
}

long MacLayout::face(int a, std::array<int, 3> c) const {
  for (int d = 0; d < 3; ++d) {
    if (periodic[d]) {
      c[d] = wrap(d, c[d]);
    } else if (d == a) {
      if (c[d] <= 0 || c[d] >= n[d]) return -1;  // wall face
      c[d] -= 1;                                 // interior faces are numbered from 1
    } else if (c[d] < 0 || c[d] >= n[d]) {
      return -1;
    }
  }
  const auto& m = dims[a];
  return static_cast<long>(offset[a] + static_cast<std::size_t>(c[0]) +
                           static_cast<std::size_t>(m[0]) *
                               (c[1] + static_cast<std::size_t>(m[1]) * c[2]));
}

std::array<int, 3> MacLayout::where(int a, std::size_t u) const {
  const auto& m = dims[a];
  std::size_t r = u - offset[a];
  std::array<int, 3> c{};
  c[0] = static_cast<int>(r % m[0]);
  r /= m[0];
  c[1] = static_cast<int>(r % m[1]);
  c[2] = static_cast<int>(r / m[1]);
  if (!periodic[a]) c[a] += 1;
  return c;
}

double MacLayout::centre_gap(int d, int s) const {
  if (periodic[d]) {
    const int lo = wrap(d, s - 1), hi = wrap(d, s);
    return 0.5 * (widths[d][lo] + widths[d][hi]);
  }
  if (s <= 0) return 0.5 * widths[d][0];
  if (s >= n[d]) return 0.5 * widths[d][n[d] - 1];
  return 0.5 * (widths[d][s - 1] + widths[d][s]);
}

double MacLayout::face_area(int a, const std::array<int, 3>& c) const {
  double A = 1;
  for (int d = 0; d < 3; ++d)
    if (d != a) A *= widths[d][wrap(d, c[d])];
  return A;
}

double MacLayout::face_volume(int a, const std::array<int, 3>& c) const {
  return face_area(a, c) * centre_gap(a, c[a]);
}

}  // namespace bedshear
