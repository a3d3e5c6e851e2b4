#pragma once
// The periodic-x solver's mode factors, interleaved: every mode's operator has the same sparsity
// pattern and Eigen's SimplicialLDLT factors them with the same ordering and elimination tree, so
// one pass over the shared pattern of L can solve all modes at once, the modes the innermost
// (contiguous, vectorised) loop. Each lane takes exactly the operations of Eigen's own solve,
//   y = P b,  L y' = y (unit lower),  y'' = D^-1 y',  L^T z = y'',  x = P^-1 z,
// in the same order and without contraction (this file is built with -ffp-contract=off), so the
// result has the bits of one SimplicialLDLT::solve per mode (tests_operators.cpp checks it).
#include <vector>

#include <Eigen/SparseCholesky>

namespace bedshear {

class InterleavedLdlt {
 public:
  using Factor = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>;
  // lane_factor[c]: the factor lane c solves with (lanes may share one). All must share the
  // pattern of L and the ordering; throws Error otherwise.
  void build(const std::vector<const Factor*>& lane_factor);
  // Solves in place the `rows x lanes` column-major block `x` (a column per lane, lanes as in
  // build), column c with lane c's factor.
  void solve(double* x) const;
  int lanes() const { return lanes_; }

 private:
  int lanes_ = 0;
  Eigen::Index n_ = 0;
  std::vector<int> perm_;          // P: y[perm_[i]] = b[i]
  std::vector<int> col_start_;     // L's strictly lower entries of column j: [col_start_[j], ..+1)
  std::vector<int> row_;           // their rows
  std::vector<double> value_;      // entry e of lane c at value_[e * lanes_ + c]
  std::vector<double> inv_diag_;   // 1 / d_i of lane c at inv_diag_[i * lanes_ + c]
  mutable std::vector<double> y_;  // rows x lanes, lane fastest
};

}  // namespace bedshear
