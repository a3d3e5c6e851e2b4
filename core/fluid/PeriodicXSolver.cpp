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

  // Real orthonormal Fourier basis, cosines (with the mean and, for even nx, the Nyquist mode)
  // before sines. A cosine takes the same value at i and nx - i and a sine the opposite, so each
  // transform acts on the line folded at x = 0, half the size (fold / unfold).
  nc_ = nx / 2 + 1;
  ns_ = nx - nc_;
  Ce_.resize(nc_, nc_);
  So_.resize(ns_, ns_);
  wave_.assign(static_cast<std::size_t>(nx), 0);
  const double pi = std::numbers::pi;
  for (int i = 0; i < nc_; ++i)
    for (int m = 0; m < nc_; ++m) {
      if (m == 0)
        Ce_(i, m) = 1 / std::sqrt(double(nx));
      else if (2 * m == nx)
        Ce_(i, m) = (i % 2 ? -1.0 : 1.0) / std::sqrt(double(nx));
      else
        Ce_(i, m) = std::sqrt(2.0 / nx) * std::cos(2 * pi * m * i / nx);
    }
  for (int i = 1; i <= ns_; ++i)
    for (int m = 1; m <= ns_; ++m)
      So_(i - 1, m - 1) = std::sqrt(2.0 / nx) * std::sin(2 * pi * m * i / nx);
  for (int m = 0; m < nc_; ++m) wave_[static_cast<std::size_t>(m)] = m;
  for (int m = 1; m <= ns_; ++m) wave_[static_cast<std::size_t>(nc_ + m - 1)] = m;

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

void PeriodicXSolver::forward(const double* b) const {
  const auto L = static_cast<Eigen::Index>(lines_);
  fe_.resize(nc_, L);
  fo_.resize(ns_, L);
  for (Eigen::Index l = 0; l < L; ++l) {
    const double* line = b + l * nx_;
    fe_(0, l) = line[0];
    for (int i = 1; i <= ns_; ++i) {
      fe_(i, l) = line[i] + line[nx_ - i];
      fo_(i - 1, l) = line[i] - line[nx_ - i];
    }
    if (nc_ > ns_ + 1) fe_(nc_ - 1, l) = line[nc_ - 1];  // even nx: the middle of the line
  }
  hat_.resize(L, nx_);  // lines x modes: each mode a contiguous column
  hat_.leftCols(nc_).noalias() = fe_.transpose() * Ce_;
  hat_.rightCols(ns_).noalias() = fo_.transpose() * So_;
}

void PeriodicXSolver::inverse(double* x) const {
  const auto L = static_cast<Eigen::Index>(lines_);
  fe_.noalias() = Ce_ * hat_.leftCols(nc_).transpose();
  fo_.noalias() = So_ * hat_.rightCols(ns_).transpose();
  for (Eigen::Index l = 0; l < L; ++l) {
    double* line = x + l * nx_;
    line[0] = fe_(0, l);
    for (int i = 1; i <= ns_; ++i) {
      line[i] = fe_(i, l) + fo_(i - 1, l);
      line[nx_ - i] = fe_(i, l) - fo_(i - 1, l);
    }
    if (nc_ > ns_ + 1) line[nc_ - 1] = fe_(nc_ - 1, l);
  }
}

void PeriodicXSolver::solve(const double* b, double* x) const {
  forward(b);
  modes_.solve(hat_.data());
  inverse(x);
}

void PeriodicXSolver::solve_per_mode(const double* b, double* x) const {
  forward(b);
  for (int m = 0; m < nx_; ++m) {
    auto column = hat_.col(m);
    column = fac_[static_cast<std::size_t>(wave_[static_cast<std::size_t>(m)])]->solve(column);
  }
  inverse(x);
}

void PeriodicXSolver::add_pin(std::vector<Eigen::Triplet<double>>& t, int nx, double pin) {
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nx; ++j) t.emplace_back(i, j, pin / nx);
}

}  // namespace bedshear
