#pragma once
// The projection's preconditioner for conjugate gradients on S = D diag(c / V) D^T (pinned):
// a damped Jacobi sweep, the periodic-x direct solve M on the x-averaged coefficients, and the
// same sweep again. Its error propagation is
//   I - B S = (I - W S) (I - M^-1 S) (I - W S),   W = w diag(sum_j |S_ij|)^-1,
// symmetric, so conjugate gradients keep their short recurrence. B is positive definite when
// the sweep contracts in the energy norm, w lambda_max(W S / w) < 2, and Gershgorin bounds that
// lambda_max by 1 on every row when the sweep divides by the absolute row sums (l1-Jacobi): any
// w < 2 is safe. On the operator's rows the couplings sum to minus the diagonal (S 1 = 0), so
// there the absolute row sum is twice the diagonal and w = 4/3 is the classical damped Jacobi
// 2/3 / S_ii; the pinned line's rows (the pin adds pin / nx to an nx x nx block) are damped more.
// M is exact where the coefficients are uniform along x; the sweeps damp the grain-scale
// variation along x that M averages out, which in a settled bed halves the iterations for two
// products with S per application (docs/fluid.md).
#include <Eigen/Dense>
#include <Eigen/Sparse>

#include "fluid/PeriodicXSolver.hpp"
#include "fluid/PoissonStencil.hpp"

namespace bedshear {

class SmoothedModePreconditioner {
 public:
  static constexpr double kOmega = 4.0 / 3.0;

  // S as a stencil, its values set; both must outlive the uses.
  void bind(const PeriodicXSolver& mean, const PoissonStencil& S);
  // z = B r.
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;

 private:
  const PeriodicXSolver* mean_ = nullptr;
  const PoissonStencil* S_ = nullptr;
  Eigen::VectorXd sweep_;  // w / (absolute row sums of S)
  mutable Eigen::VectorXd t_, c_;
};

}  // namespace bedshear
