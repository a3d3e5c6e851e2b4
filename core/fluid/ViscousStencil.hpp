#pragma once
// The scaled viscous operator nu V^-1 K applied as a seven-point stencil. K's off-diagonal
// coefficients depend only on the component, the direction and the layer k (x and y are uniform,
// only z may be stretched), so they are held per (component, k) and only the diagonal per
// unknown: about a third of the memory traffic of a sparse product, which this operator's
// products (twenty per fluid step) are bound by. Built from K itself and checked against it
// entry by entry; apply() equals K_scaled * v up to the summation order.
#include <array>
#include <vector>

#include "fluid/MacOperators.hpp"

namespace bedshear {

class ViscousStencil {
 public:
  using RowMat = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  ViscousStencil() = default;
  // `scaled` is nu V^-1 K on the layout of `lay`. Throws Error if it is not a seven-point
  // operator with per-layer coefficients (it always is for a MacOperators K).
  ViscousStencil(const MacLayout& lay, const RowMat& scaled);
  void apply(const double* v, double* out) const;

 private:
  struct Block {
    std::size_t offset = 0;
    int mx = 0, my = 0, mz = 0;
    bool periodic_y = false;
    std::vector<double> cx, cy, cz_down, cz_up;  // per layer k, minus the off-diagonal entry
  };
  std::array<Block, 3> blocks_;
  std::vector<double> diag_;
};

}  // namespace bedshear
