#pragma once
// Direct solver for an x-invariant symmetric operator on a periodic-x block (x fastest):
// M = I_x (x) K2 + T_x (x) diag(ax), with T_x the periodic second difference. A real Fourier basis
// Q in x diagonalises T_x (eigenvalues 2 - 2 cos(2 pi m / nx)), so M^{-1} b = Q (K2 + mu_m ax)^{-1}
// Q^T b: one small sparse Cholesky per wavenumber (Eigen SimplicialLDLT) and two transforms, each
// two dense products on the line folded at x = 0 (cosines on its even part, sines on its odd).
// The modes' solves run interleaved (InterleavedLdlt), with the bits of one solve per mode.
// It is exact for uniform coefficients and a preconditioner (x-averaged coefficients) otherwise.
#include <memory>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "fluid/InterleavedLdlt.hpp"

namespace bedshear {

using SpMat = Eigen::SparseMatrix<double>;

class PeriodicXSolver {
 public:
  // M must be x-invariant (only its first x-slab and x couplings are read). `pin` > 0 adds
  // pin * v v^T, v the unit x-mean on line 0, to make a pure-Neumann operator definite; the
  // operator it stands for must carry the same term (add_pin).
  void factor(const SpMat& M, int nx, std::size_t lines, double pin = 0);
  void solve(const double* b, double* x) const;
  // The same with one Eigen solve per mode: the reference the interleaved solve is tested against.
  void solve_per_mode(const double* b, double* x) const;
  bool ready() const { return !fac_.empty(); }
  static void add_pin(std::vector<Eigen::Triplet<double>>& t, int nx, double pin);

 private:
  int nx_ = 0;
  std::size_t lines_ = 0;
  void forward(const double* b) const;  // hat_ = (Q^T B)^T
  void inverse(double* x) const;        // X = Q hat_^T
  int nc_ = 0, ns_ = 0;                 // cosine and sine modes
  Eigen::MatrixXd Ce_;                  // cosines at i = 0 .. nc_ - 1 (the folded line)
  Eigen::MatrixXd So_;                  // sines at i = 1 .. ns_
  std::vector<int> wave_;               // wavenumber of each mode (cosines, then sines)
  std::vector<std::unique_ptr<Eigen::SimplicialLDLT<SpMat>>> fac_;
  InterleavedLdlt modes_;                                    // fac_ with a lane per mode
  std::vector<Eigen::Index> pattern_outer_, pattern_inner_;  // of the analysed K2
  mutable Eigen::MatrixXd hat_, fe_, fo_;
};

}  // namespace bedshear
