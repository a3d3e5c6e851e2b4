#pragma once
// The projection's preconditioner for conjugate gradients on S = D diag(c / V) D^T (pinned):
// a damped Jacobi sweep, the periodic-x direct solve M on the x-averaged coefficients, and the
// same sweep again. Its error propagation is
//   I - B S = (I - w D^-1 S) (I - M^-1 S) (I - w D^-1 S),   D = diag(S),
// symmetric, so conjugate gradients keep their short recurrence, and B is positive definite when
// the sweep contracts in the energy norm, w < 2 / lambda_max(D^-1 S). Gershgorin bounds
// lambda_max(D^-1 S) by 1 + (off-diagonal row sum) / diagonal: 2 for the 7-point rows and just
// under 3 for the pinned line (its pin adds pin / nx to every entry of an nx x nx block), so
// w = 2/3 is safe on every row. M is exact where the coefficients are uniform along x; the
// sweeps damp the grain-scale variation along x that M averages out, which in a settled bed
// halves the iterations for one more product with S per application (docs/fluid.md).
#include <Eigen/Dense>
#include <Eigen/Sparse>

#include "fluid/PeriodicXSolver.hpp"
#include "fluid/PoissonStencil.hpp"

namespace bedshear {

class SmoothedModePreconditioner {
 public:
  static constexpr double kOmega = 2.0 / 3.0;

  // S as a stencil, its values set; both must outlive the uses.
  void bind(const PeriodicXSolver& mean, const PoissonStencil& S);
  // z = B r.
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;

 private:
  const PeriodicXSolver* mean_ = nullptr;
  const PoissonStencil* S_ = nullptr;
  Eigen::VectorXd sweep_;  // w / diag(S)
  mutable Eigen::VectorXd t_, c_;
};

}  // namespace bedshear
