#include "fluid/PoissonOperator.hpp"

#include <algorithm>

#include "common/Error.hpp"

namespace bedshear {

SpMat PoissonOperator::reference(const MacOperators& ops, const Eigen::VectorXd& coef, double pin) {
  const Eigen::VectorXd w = coef.cwiseQuotient(ops.volume);
  SpMat S = ops.D * w.asDiagonal() * SpMat(ops.D.transpose());
  if (pin > 0) {
    std::vector<Eigen::Triplet<double>> t;
    PeriodicXSolver::add_pin(t, ops.lay.n[0], pin);
    SpMat P(S.rows(), S.cols());
    P.setFromTriplets(t.begin(), t.end());
    S += P;
  }
  return S;
}

PoissonOperator::PoissonOperator(const MacOperators& ops, bool with_pin) : ops_(ops) {
  S_ = reference(ops, Eigen::VectorXd::Ones(ops.volume.size()), with_pin ? 1.0 : 0.0);
  S_.makeCompressed();
  const SpMat& D = ops.D;
  const SpMat Dt = D.transpose();  // column j: the faces of cell j, increasing
  const auto slots = static_cast<std::size_t>(S_.nonZeros());
  auto slot_of = [&](Eigen::Index i, Eigen::Index j) {
    const int* first = S_.innerIndexPtr() + S_.outerIndexPtr()[j];
    const int* last = S_.innerIndexPtr() + S_.outerIndexPtr()[j + 1];
    const int* it = std::lower_bound(first, last, static_cast<int>(i));
    if (it == last || *it != i) throw Error("fluid: the Poisson pattern misses an entry");
    return static_cast<std::size_t>(it - S_.innerIndexPtr());
  };
  // Two passes (count, then fill in order) rather than a list per slot: the grid's slots are
  // many and small. Within a slot the terms come in increasing face order, as in the product.
  auto each_term = [&](auto&& use) {
    for (Eigen::Index j = 0; j < Dt.outerSize(); ++j)
      for (SpMat::InnerIterator kt(Dt, j); kt; ++kt)
        for (SpMat::InnerIterator it(D, kt.row()); it; ++it)
          use(slot_of(it.row(), j), Term{kt.row(), it.value(), kt.value()});
  };
  std::vector<std::size_t> count(slots, 0);
  each_term([&](std::size_t s, const Term&) { ++count[s]; });
  slot_end_.resize(slots);
  std::size_t total = 0;
  for (std::size_t s = 0; s < slots; ++s) slot_end_[s] = total += count[s];
  terms_.resize(total);
  std::vector<std::size_t> next(slots);
  for (std::size_t s = 0; s < slots; ++s) next[s] = slot_end_[s] - count[s];
  each_term([&](std::size_t s, const Term& t) { terms_[next[s]++] = t; });
  pinned_.assign(slots, 0);
  if (with_pin) {
    const int nx = ops.lay.n[0];
    for (int j = 0; j < nx; ++j)
      for (int i = 0; i < nx; ++i) pinned_[slot_of(i, j)] = 1;
  }
}

const SpMat& PoissonOperator::assemble(const Eigen::VectorXd& coef, double pin) {
  w_ = coef.cwiseQuotient(ops_.volume);
  double* v = S_.valuePtr();
  const double p = pin / ops_.lay.n[0];
  std::size_t t = 0;
  for (std::size_t s = 0; s < slot_end_.size(); ++s) {
    double sum = 0;
    if (t < slot_end_[s]) {
      sum = (terms_[t].a * w_[terms_[t].face]) * terms_[t].b;
      for (++t; t < slot_end_[s]; ++t) sum += (terms_[t].a * w_[terms_[t].face]) * terms_[t].b;
    }
    v[s] = pinned_[s] && pin > 0 ? sum + p : sum;
  }
  return S_;
}

}  // namespace bedshear
