#include "fluid/PoissonStencil.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/Error.hpp"

namespace bedshear {

namespace {
long slot(const SpMat& S, long row, long col) {
  const int* first = S.innerIndexPtr() + S.outerIndexPtr()[col];
  const int* last = S.innerIndexPtr() + S.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(first, last, static_cast<int>(row));
  return it == last || *it != row ? -1 : static_cast<long>(it - S.innerIndexPtr());
}
}  // namespace

PoissonStencil::PoissonStencil(const MacLayout& lay, const SpMat& S)
    : nx_(lay.n[0]), ny_(lay.n[1]), nz_(lay.n[2]), periodic_y_(lay.periodic[1]) {
  if (!S.isCompressed()) throw Error("poisson stencil: the operator must be compressed");
  const long C = static_cast<long>(lay.cells()), nx = nx_, line = nx, slab = nx * ny_;
  slot_diag_.assign(static_cast<std::size_t>(C), -1);
  slot_low_.assign(static_cast<std::size_t>(C), {-1, -1, -1});
  faces_low_.assign(static_cast<std::size_t>(C), {1, 1, 1});
  std::vector<int> accounted(static_cast<std::size_t>(S.nonZeros()), 0);
  auto take = [&](long row, long col) {
    const long s = slot(S, row, col);
    if (s < 0) throw Error("poisson stencil: the operator misses a stencil entry");
    accounted[static_cast<std::size_t>(s)] = 1;
    return s;
  };
  for (long c = 0; c < C; ++c) {
    const long i = c % line, j = (c / line) % ny_, k = c / slab;
    const auto u = static_cast<std::size_t>(c);
    slot_diag_[u] = take(c, c);
    std::array<long, 3> low = {c - i + (i > 0 ? i - 1 : nx - 1), -1, k > 0 ? c - slab : -1};
    if (j > 0)
      low[1] = c - line;
    else if (periodic_y_)
      low[1] = c + line * (ny_ - 1);
    const std::array<int, 3> two = {nx_ == 2, periodic_y_ && ny_ == 2, 0};
    for (int d = 0; d < 3; ++d) {
      if (low[d] < 0 || low[d] == c) continue;
      slot_low_[u][d] = take(c, low[d]);
      take(low[d], c);
      faces_low_[u][d] = two[d] ? 2 : 1;
    }
  }
  // What is left can only be the pin's block.
  for (long col = 0; col < C; ++col)
    for (int s = S.outerIndexPtr()[col]; s < S.outerIndexPtr()[col + 1]; ++s)
      if (!accounted[static_cast<std::size_t>(s)] && (col >= nx || S.innerIndexPtr()[s] >= nx))
        throw Error("poisson stencil: the operator is not a seven-point operator with a pin");
  diag_.assign(static_cast<std::size_t>(C), 0.0);
  full_diag_ = row_abs_ = lx_ = ly_ = lz_ = diag_;
}

void PoissonStencil::set(const SpMat& S, double pin) {
  const double* v = S.valuePtr();
  for (std::size_t c = 0; c < row_abs_.size(); ++c) {  // column c is row c
    double sum = 0;
    for (int s = S.outerIndexPtr()[c]; s < S.outerIndexPtr()[c + 1]; ++s) sum += std::abs(v[s]);
    row_abs_[c] = sum;
  }
  pin_entry_ = pin > 0 ? pin / nx_ : 0.0;
  std::array<std::vector<double>*, 3> low = {&lx_, &ly_, &lz_};
  for (std::size_t c = 0; c < diag_.size(); ++c) {
    const bool pinned = c < static_cast<std::size_t>(nx_);
    full_diag_[c] = v[slot_diag_[c]];
    diag_[c] = pinned ? full_diag_[c] - pin_entry_ : full_diag_[c];
    for (int d = 0; d < 3; ++d) {
      const long s = slot_low_[c][d];
      double value = s < 0 ? 0.0 : v[s];
      if (s >= 0 && pinned && d == 0) value -= pin_entry_;  // x-neighbours share the line
      (*low[d])[c] = value / faces_low_[c][d];
    }
  }
}

template <bool WithA>
void PoissonStencil::apply(const double* a, const double* x, double* out) const {
  const long nx = nx_, ny = ny_, nz = nz_, slab = nx * ny;
  const double* dg = diag_.data();
  const double *lx = lx_.data(), *ly = ly_.data(), *lz = lz_.data();
  double pinned_sum = 0;
  if (pin_entry_ > 0)
    for (long i = 0; i < nx; ++i) pinned_sum += x[i];
  for (long k = 0; k < nz; ++k)
    for (long j = 0; j < ny; ++j) {
      const long base = nx * (j + ny * k);
      // Neighbour lines; a missing one (a wall) points at this line with its coupling zeroed.
      const bool has_n = j + 1 < ny || periodic_y_, has_u = k + 1 < nz;
      const long s = j > 0 ? base - nx : (periodic_y_ ? base + nx * (ny - 1) : base);
      const long n = j + 1 < ny ? base + nx : (periodic_y_ ? base - nx * (ny - 1) : base);
      const long dn = k > 0 ? base - slab : base, up = has_u ? base + slab : base;
      const double wn = has_n ? 1.0 : 0.0, wu = has_u ? 1.0 : 0.0;
      auto row = [&](long i, long w, long e) {
        const long c = base + i;
        const double sx = dg[c] * x[c] + lx[c] * x[w] + lx[e] * x[e] + ly[c] * x[s + i] +
                          wn * ly[n + i] * x[n + i] + lz[c] * x[dn + i] +
                          wu * lz[up + i] * x[up + i];
        if constexpr (WithA)
          out[c] = a[c] - sx;
        else
          out[c] = sx;
      };
      row(0, base + nx - 1, nx > 1 ? base + 1 : base);
      for (long i = 1; i + 1 < nx; ++i) row(i, base + i - 1, base + i + 1);
      if (nx > 1) row(nx - 1, base + nx - 2, base);
    }
  if (pin_entry_ > 0)
    for (long i = 0; i < nx; ++i) out[i] -= (WithA ? 1.0 : -1.0) * pin_entry_ * pinned_sum;
}

void PoissonStencil::residual(const double* a, const double* x, double* out) const {
  apply<true>(a, x, out);
}

void PoissonStencil::product(const double* x, double* out) const {
  apply<false>(nullptr, x, out);
}

}  // namespace bedshear
