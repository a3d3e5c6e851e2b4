#pragma once
// The projection's operator S = D diag(c / V_f) D^T (+ the pin of PeriodicXSolver::add_pin) for
// face coefficients c that change every fluid step on a fixed grid. The pattern is built once;
// each assembly refills the values in place, term by term in the order of Eigen's sparse
// product (S_ij = sum over the faces k of cell j, increasing, of (D_ik w_k) D_jk), so the
// result has the bits of `reference` without its symbolic work and allocations.
#include <vector>

#include "fluid/MacOperators.hpp"

namespace bedshear {

class PoissonOperator {
 public:
  // with_pin: the operator carries the pin (its value given at each assembly).
  PoissonOperator(const MacOperators& ops, bool with_pin);
  const SpMat& assemble(const Eigen::VectorXd& coef, double pin = 0);
  const SpMat& matrix() const { return S_; }
  // The plain assembly by sparse products.
  static SpMat reference(const MacOperators& ops, const Eigen::VectorXd& coef, double pin);

 private:
  struct Term {
    Eigen::Index face;
    double a, b;  // D_ik, D_jk
  };
  const MacOperators& ops_;
  SpMat S_;
  std::vector<Term> terms_;
  std::vector<std::size_t> slot_end_;  // terms of slot s: [slot_end_[s - 1], slot_end_[s])
  std::vector<int> pinned_;            // 1 where the pin adds pin / nx
  Eigen::VectorXd w_;
};

}  // namespace bedshear
