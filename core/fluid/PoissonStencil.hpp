#pragma once
// The projection's operator S = D diag(c / V) D^T (PoissonOperator, pinned) applied as a
// seven-point stencil. Each cell holds its diagonal and the coupling to its lower neighbour
// along x, y and z; the upper couplings are the next cells' lower ones (S is symmetric). The pin
// (pin / nx on every entry of the first line's nx x nx block) is applied as the rank-one term it
// is. Against the sparse product's gathered sums, one pass of contiguous loads that vectorises
// along x; conjugate gradients take three of them per iteration (Projection).
// Built from the pattern of S and checked against it: every entry is a stencil coupling or pin.
#include <array>
#include <vector>

#include "fluid/MacLayout.hpp"
#include "fluid/PeriodicXSolver.hpp"

namespace bedshear {

class PoissonStencil {
 public:
  PoissonStencil() = default;
  // `S` fixes the pattern (the pinned PoissonOperator's); throws Error if an entry is neither.
  PoissonStencil(const MacLayout& lay, const SpMat& S);
  // Takes the values of S, assembled with `pin` on the pattern given at construction.
  void set(const SpMat& S, double pin);
  // out = a - S x (out may be a).
  void residual(const double* a, const double* x, double* out) const;
  // out = S x.
  void product(const double* x, double* out) const;
  // diag(S) and sum_j |S_ij|, pin included.
  const std::vector<double>& diagonal() const { return full_diag_; }
  const std::vector<double>& absolute_row_sums() const { return row_abs_; }

 private:
  template <bool WithA>
  void apply(const double* a, const double* x, double* out) const;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  bool periodic_y_ = false;
  std::vector<double> diag_, full_diag_, row_abs_, lx_, ly_, lz_;  // lower couplings, pin left out
  double pin_entry_ = 0;                                           // pin / nx
  // Slots in S's values: the diagonal, the lower neighbours along x, y, z (-1: none or itself),
  // and how many faces join the pair (two along a periodic direction of two cells).
  std::vector<long> slot_diag_;
  std::vector<std::array<long, 3>> slot_low_;
  std::vector<std::array<int, 3>> faces_low_;
};

}  // namespace bedshear
