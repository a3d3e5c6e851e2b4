#include "fluid/PeriodicXSolver.hpp"

#include <cmath>
#include <numbers>

#include "common/Error.hpp"

namespace bedshear {

void PeriodicXSolver::factor(const SpMat& M, int nx, std::size_t lines, double pin) {
  nx_ = nx;
  lines_ = lines;
  const auto L = static_cast<Eigen::Index>(lines);
  // First slab and the x coupling of each line.
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd ax = Eigen::VectorXd::Zero(L);
  for (Eigen::Index col = 0; col < M.outerSize(); ++col) {
    if (col % nx != 0) continue;
    for (SpMat::InnerIterator it(M, col); it; ++it) {
      const Eigen::Index row = it.row();
      if (row % nx == 0) t.emplace_back(row / nx, col / nx, it.value());
      if (nx >= 2 && row == col + 1) ax[col / nx] = -it.value() / (nx == 2 ? 2.0 : 1.0);
    }
  }
  SpMat K2(L, L);
  K2.setFromTriplets(t.begin(), t.end());
  if (nx >= 2)
    for (Eigen::Index q = 0; q < L; ++q) K2.coeffRef(q, q) -= 2 * ax[q];

  // Real orthonormal Fourier basis.
  Q_.resize(nx, nx);
  wave_.assign(static_cast<std::size_t>(nx), 0);
  const double pi = std::numbers::pi;
  for (int i = 0; i < nx; ++i) Q_(i, 0) = 1 / std::sqrt(double(nx));
  int col = 1;
  for (int m = 1; 2 * m < nx; ++m) {
    for (int i = 0; i < nx; ++i) {
      Q_(i, col) = std::sqrt(2.0 / nx) * std::cos(2 * pi * m * i / nx);
      Q_(i, col + 1) = std::sqrt(2.0 / nx) * std::sin(2 * pi * m * i / nx);
    }
    wave_[col] = wave_[col + 1] = m;
    col += 2;
  }
  if (nx % 2 == 0 && nx >= 2) {
    for (int i = 0; i < nx; ++i) Q_(i, col) = (i % 2 ? -1.0 : 1.0) / std::sqrt(double(nx));
    wave_[col] = nx / 2;
  }

  // The modes' operators share the pattern of K2 (diagonal entries only change), and so do the
  // operators of the next call on the same grid: the symbolic analysis (ordering, elimination
  // tree) is kept, which gives the same factors as a fresh one.
  K2.makeCompressed();
  std::vector<Eigen::Index> outer(K2.outerIndexPtr(), K2.outerIndexPtr() + L + 1);
  std::vector<Eigen::Index> inner(K2.innerIndexPtr(), K2.innerIndexPtr() + K2.nonZeros());
  const std::size_t modes = static_cast<std::size_t>(nx) / 2 + 1;
  const bool reuse = fac_.size() == modes && outer == pattern_outer_ && inner == pattern_inner_;
  if (!reuse) {
    fac_.clear();
    pattern_outer_ = std::move(outer);
    pattern_inner_ = std::move(inner);
  }
  for (int m = 0; m <= nx / 2; ++m) {
    SpMat A = K2;
    const double mu = 2 - 2 * std::cos(2 * pi * m / nx);
    for (Eigen::Index q = 0; q < L; ++q) A.coeffRef(q, q) += mu * ax[q];
    if (m == 0 && pin > 0) A.coeffRef(0, 0) += pin;
    if (!reuse) {
      fac_.push_back(std::make_unique<Eigen::SimplicialLDLT<SpMat>>());
      fac_.back()->analyzePattern(A);
    }
    auto& f = *fac_[static_cast<std::size_t>(m)];
    f.factorize(A);
    if (f.info() != Eigen::Success) {
      fac_.clear();
      throw NumericalError("fluid: factorisation of a periodic-x mode operator failed");
    }
  }
  std::vector<const InterleavedLdlt::Factor*> lanes;
  for (int c = 0; c < nx; ++c) lanes.push_back(fac_[static_cast<std::size_t>(wave_[c])].get());
  modes_.build(lanes);
}

void PeriodicXSolver::solve(const double* b, double* x) const {
  const auto L = static_cast<Eigen::Index>(lines_);
  Eigen::Map<const Eigen::MatrixXd> B(b, nx_, L);
  Eigen::Map<Eigen::MatrixXd> X(x, nx_, L);
  hat_.noalias() = B.transpose() * Q_;  // lines x modes: each mode a contiguous column
  modes_.solve(hat_.data());
  X.noalias() = Q_ * hat_.transpose();
}

void PeriodicXSolver::solve_per_mode(const double* b, double* x) const {
  const auto L = static_cast<Eigen::Index>(lines_);
  Eigen::Map<const Eigen::MatrixXd> B(b, nx_, L);
  Eigen::Map<Eigen::MatrixXd> X(x, nx_, L);
  hat_.noalias() = B.transpose() * Q_;
  // The cosine and sine columns of a wavenumber are adjacent and share a factor: solved as one
  // two-column block (column by column inside, so the same bits as two solves).
  for (int m = 0; m < nx_;) {
    int k = 1;
    while (m + k < nx_ && wave_[m + k] == wave_[m]) ++k;
    auto block = hat_.middleCols(m, k);
    block = fac_[wave_[m]]->solve(block);
    m += k;
  }
  X.noalias() = Q_ * hat_.transpose();
}

void PeriodicXSolver::add_pin(std::vector<Eigen::Triplet<double>>& t, int nx, double pin) {
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nx; ++j) t.emplace_back(i, j, pin / nx);
}

}  // namespace bedshear
