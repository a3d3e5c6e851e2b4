#pragma once
// Convection in divergence form, div(alpha u u), on the staggered grid (the paper's Eq. 6 writes
// it so): for each velocity unknown u_a, the sum over its MAC control volume's sides of the flux
// (alpha u_b) u_a, each flux shared by the two control volumes either side of it. The sum over
// all unknowns of V * div(alpha u u) therefore telescopes: convection moves momentum, it does not
// make any (exactly, in floating point up to the summation order, in periodic directions; the
// walls pass no flux since u_b = 0 on them).
//   b = a: flux alpha_c u_c^2 at the cell centres either side (u_c the mean of the two faces);
//   b != a: flux at the edges, u_b the mean of the two b-faces there, u_a the mean of the two
//           a-faces, alpha the mean of their face void fractions.
#include <array>

#include "fluid/MacOperators.hpp"

namespace bedshear {

class Convection {
 public:
  using RowMat = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  explicit Convection(const MacOperators& ops);

  // Void fractions held during a step (faces as the solver uses them, and cells).
  void set_alpha(const Eigen::VectorXd& alpha_faces, const Eigen::VectorXd& alpha_cells);
  // out = div(alpha u u) at every unknown, per unit control volume (m/s^2 times alpha).
  void apply(const Eigen::VectorXd& u, Eigen::VectorXd& out) const;

 private:
  std::size_t n_ = 0;
  std::array<Eigen::Index, 3> begin_{}, length_{};
  std::array<RowMat, 3> centre_;       // u_a at the cell centres (cells x block a)
  std::array<RowMat, 3> centre_diff_;  // (F(c+) - F(c-)) / gap (block a x cells)
  std::array<RowMat, 3> edge_normal_;  // u_b at the +b edge of each unknown (a != b rows)
  std::array<RowMat, 3> edge_along_;   // u_a there
  std::array<RowMat, 3> edge_diff_;    // (F(+b) - F(-b)) / width_b
  std::array<Eigen::VectorXd, 3> alpha_edge_;
  Eigen::VectorXd alpha_cells_;
  mutable Eigen::VectorXd flux_, along_, centre_u_;
};

}  // namespace bedshear
