#include "fluid/ViscousStencil.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/Error.hpp"

namespace bedshear {

namespace {
// How far the entries of one layer may differ: cell widths are differences of face positions,
// each rounded to an ulp of the largest coordinate, so a width is exact to 2 eps max|x| / h
// and a coefficient (area over distance, a few widths) to a few times that. Relative to the
// narrowest cell: 1e-12 holds for 42 cells over a box at the origin, not for 4 000 of them
// (eps n = 1e-12) or a box far from it.
double layer_tolerance(const MacLayout& lay) {
  double worst = 0;
  for (int d = 0; d < 3; ++d) {
    const auto& f = lay.faces[d];
    const auto& w = lay.widths[d];
    if (f.empty() || w.empty()) continue;
    const double reach = std::max(std::abs(f.front()), std::abs(f.back()));
    worst = std::max(worst, reach / *std::min_element(w.begin(), w.end()));
  }
  return std::max(1e-12, 16 * std::numeric_limits<double>::epsilon() * worst);
}
}  // namespace

ViscousStencil::ViscousStencil(const MacLayout& lay, const RowMat& scaled) {
  diag_.assign(lay.size, 0.0);
  const double tol = layer_tolerance(lay);
  for (int a = 0; a < 3; ++a) {
    Block& b = blocks_[a];
    b.offset = lay.offset[a];
    b.mx = lay.dims[a][0], b.my = lay.dims[a][1], b.mz = lay.dims[a][2];
    b.periodic_y = lay.periodic[1];
    for (auto* c : {&b.cx, &b.cy, &b.cz_down, &b.cz_up}) c->assign(b.mz, 0.0);
    std::vector<bool> set(4 * static_cast<std::size_t>(b.mz), false);
    const std::size_t line = static_cast<std::size_t>(b.mx), slab = line * b.my;
    for (std::size_t q = 0; q < lay.block(a); ++q) {
      const std::size_t r = b.offset + q;
      const int i = static_cast<int>(q % line), j = static_cast<int>((q / line) % b.my),
                k = static_cast<int>(q / slab);
      for (RowMat::InnerIterator it(scaled, static_cast<Eigen::Index>(r)); it; ++it) {
        const auto col = static_cast<std::size_t>(it.col());
        if (col == r) {
          diag_[r] += it.value();
          continue;
        }
        if (col < b.offset || col >= b.offset + lay.block(a))
          throw Error("viscous stencil: K couples components");
        const std::size_t cq = col - b.offset;
        const int ci = static_cast<int>(cq % line), cj = static_cast<int>((cq / line) % b.my),
                  ck = static_cast<int>(cq / slab);
        int slot;
        if (cj == j && ck == k && ci != i)
          slot = 0;
        else if (ci == i && ck == k && cj != j)
          slot = 1;
        else if (ci == i && cj == j && ck == k - 1)
          slot = 2;
        else if (ci == i && cj == j && ck == k + 1)
          slot = 3;
        else
          throw Error("viscous stencil: K is not a seven-point operator");
        std::vector<double>& c = slot == 0   ? b.cx
                                 : slot == 1 ? b.cy
                                 : slot == 2 ? b.cz_down
                                             : b.cz_up;
        // Two cells along a periodic direction: both neighbours are one unknown, K holds the sum.
        const bool doubled = (slot == 0 && b.mx == 2) || (slot == 1 && b.periodic_y && b.my == 2);
        const double value = doubled ? -0.5 * it.value() : -it.value();
        const std::size_t s = 4 * static_cast<std::size_t>(k) + static_cast<std::size_t>(slot);
        if (!set[s]) c[static_cast<std::size_t>(k)] = value, set[s] = true;
        // Cell widths are differences of face positions: equal to a few ulps, not bit for bit.
        if (std::abs(c[static_cast<std::size_t>(k)] - value) > tol * std::abs(value))
          throw Error("viscous stencil: coefficients vary within a layer");
      }
    }
  }
}

void ViscousStencil::apply(const double* v, double* out) const {
  for (const Block& b : blocks_) {
    const long mx = b.mx, line = mx, slab = mx * b.my;
    for (long k = 0; k < b.mz; ++k) {
      const double cx = b.cx[k], cy = b.cy[k], cd = k > 0 ? b.cz_down[k] : 0.0,
                   cu = k + 1 < b.mz ? b.cz_up[k] : 0.0;
      for (long j = 0; j < b.my; ++j) {
        const long base = static_cast<long>(b.offset) + line * (j + b.my * k);
        // y neighbours: the wrapped line if periodic, none (a wall) at the block's edges.
        const bool has_s = j > 0 || b.periodic_y, has_n = j + 1 < b.my || b.periodic_y;
        const long south = base + (j > 0 ? -line : line * (b.my - 1));
        const long north = base + (j + 1 < b.my ? line : -line * (b.my - 1));
        const double ws = has_s ? cy : 0.0, wn = has_n ? cy : 0.0;
        const long down = k > 0 ? base - slab : base, up = k + 1 < b.mz ? base + slab : base;
        for (long i = 0; i < mx; ++i) {
          const long r = base + i;
          const long w = base + (i > 0 ? i - 1 : mx - 1), e = base + (i + 1 < mx ? i + 1 : 0);
          out[r] = diag_[static_cast<std::size_t>(r)] * v[r] - cx * (v[w] + v[e]) -
                   ws * v[south + i] - wn * v[north + i] - cd * v[down + i] - cu * v[up + i];
        }
      }
    }
  }
}

}  // namespace bedshear
