#include "fluid/InterleavedLdlt.hpp"

#include <algorithm>

#include "common/Error.hpp"

namespace bedshear {

void InterleavedLdlt::build(const std::vector<const Factor*>& lane_factor) {
  lanes_ = static_cast<int>(lane_factor.size());
  if (lanes_ == 0) throw Error("fluid: interleaved factors need at least one lane");
  const Factor& f0 = *lane_factor[0];
  n_ = f0.vectorD().size();
  const auto lanes = static_cast<std::size_t>(lanes_);
  const auto& P0 = f0.permutationP().indices();
  perm_.assign(P0.data(), P0.data() + P0.size());
  if (perm_.empty())
    for (Eigen::Index i = 0; i < n_; ++i) perm_.push_back(static_cast<int>(i));
  // The pattern as Eigen's triangular solves walk it: each column's entries below the diagonal.
  const auto& L0 = f0.matrixL().nestedExpression();
  col_start_.assign(1, 0);
  row_.clear();
  for (Eigen::Index j = 0; j < n_; ++j) {
    for (Factor::MatrixType::InnerIterator it(L0, j); it; ++it)
      if (it.index() > j) row_.push_back(static_cast<int>(it.index()));
    col_start_.push_back(static_cast<int>(row_.size()));
  }
  value_.assign(row_.size() * lanes, 0.0);
  inv_diag_.assign(static_cast<std::size_t>(n_) * lanes, 0.0);
  for (std::size_t c = 0; c < lanes; ++c) {
    const Factor& f = *lane_factor[c];
    const auto& P = f.permutationP().indices();
    const bool same_order =
        f.vectorD().size() == n_ &&
        (P.size() == 0 ? perm_.size() == static_cast<std::size_t>(n_)
                       : std::equal(P.data(), P.data() + P.size(), perm_.begin(), perm_.end()));
    if (!same_order) throw Error("fluid: interleaved factors differ in ordering");
    const auto& L = f.matrixL().nestedExpression();
    std::size_t e = 0;
    for (Eigen::Index j = 0; j < n_; ++j) {
      for (Factor::MatrixType::InnerIterator it(L, j); it; ++it) {
        if (it.index() <= j) continue;
        if (e >= row_.size() || row_[e] != it.index())
          throw Error("fluid: interleaved factors differ in pattern");
        value_[e * lanes + c] = it.value();
        ++e;
      }
      if (static_cast<int>(e) != col_start_[static_cast<std::size_t>(j) + 1])
        throw Error("fluid: interleaved factors differ in pattern");
    }
    // Eigen applies D^-1 as the product (1 / d_i) y_i.
    for (Eigen::Index i = 0; i < n_; ++i)
      inv_diag_[static_cast<std::size_t>(i) * lanes + c] = 1.0 / f.vectorD()[i];
  }
  y_.assign(static_cast<std::size_t>(n_) * lanes, 0.0);
}

// The widest instruction set the machine has, picked at load time; without contraction all give
// the same bits.
__attribute__((target_clones("avx512f", "avx2", "default"))) void InterleavedLdlt::solve(
    double* x) const {
  const auto lanes = static_cast<std::size_t>(lanes_);
  const auto n = static_cast<std::size_t>(n_);
  double* y = y_.data();
  for (std::size_t i = 0; i < n; ++i) {
    double* yi = y + static_cast<std::size_t>(perm_[i]) * lanes;
    for (std::size_t c = 0; c < lanes; ++c) yi[c] = x[c * n + i];
  }
  // L y' = y, column by column: y_r -= y_j L_rj.
  for (std::size_t j = 0; j < n; ++j) {
    const double* yj = y + j * lanes;
    for (int e = col_start_[j]; e < col_start_[j + 1]; ++e) {
      double* yr = y + static_cast<std::size_t>(row_[static_cast<std::size_t>(e)]) * lanes;
      const double* l = value_.data() + static_cast<std::size_t>(e) * lanes;
      // Eigen skips a column whose value is zero; the select keeps its bits (a zero's sign).
      for (std::size_t c = 0; c < lanes; ++c) {
        const double t = yj[c], r = yr[c] - t * l[c];
        yr[c] = t != 0 ? r : yr[c];
      }
    }
  }
  for (std::size_t k = 0; k < n * lanes; ++k) y[k] = inv_diag_[k] * y[k];
  // L^T z = y'', row by row from the last: z_j = y_j - sum_r L_rj z_r.
  for (std::size_t j = n; j-- > 0;) {
    double* yj = y + j * lanes;
    for (int e = col_start_[j]; e < col_start_[j + 1]; ++e) {
      const double* yr = y + static_cast<std::size_t>(row_[static_cast<std::size_t>(e)]) * lanes;
      const double* l = value_.data() + static_cast<std::size_t>(e) * lanes;
      for (std::size_t c = 0; c < lanes; ++c) yj[c] -= l[c] * yr[c];
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double* yi = y + static_cast<std::size_t>(perm_[i]) * lanes;
    for (std::size_t c = 0; c < lanes; ++c) x[c * n + i] = yi[c];
  }
}

}  // namespace bedshear
