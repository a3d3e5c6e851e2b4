#pragma once
// Pressure projection of the volume-averaged continuity equation d(alpha)/dt + div(alpha u) = 0:
// given a predicted u*, find phi with
//   u = u* - s c G phi,   D(alpha_f u) + V d(alpha)/dt = 0   =>   D diag(alpha_f c) G phi = r,
// where c is a per-face weight (1, or 1/(1 + dt beta/(rho alpha)) with implicit drag). The
// operator S = D diag(alpha_f c / V_f) D^T is symmetric; its constant null space (Neumann walls,
// periodic sides) is removed by pinning the x-mean of one line (see PeriodicXSolver::add_pin).
// Uniform coefficients along x: the periodic-x direct solver is exact. Otherwise: conjugate
// gradients (Eigen's algorithm, on PoissonStencil's products) preconditioned by that solver built
// on the x-averaged coefficients between two damped Jacobi sweeps (SmoothedModePreconditioner).
#include <vector>

#include "fluid/MacOperators.hpp"
#include "fluid/PoissonOperator.hpp"
#include "fluid/PoissonStencil.hpp"
#include "fluid/SmoothedModePreconditioner.hpp"

namespace bedshear {

class Projection {
 public:
  explicit Projection(const MacOperators& ops)
      : ops_(ops),
        full_operator_(ops, true),
        mean_operator_(ops, false),
        stencil_(ops.lay, full_operator_.matrix()) {}
  // Face coefficient alpha_f c (velocity-sized). Assembles when it changes. The x-averaged
  // solver is refactored when its x-mean changes if the coefficients are uniform along x (it is
  // the solve), and otherwise (it preconditions) once the x-mean on some face has moved by more
  // than kRefactorDrift of the one it was factored at: a mismatch that small adds about nothing
  // to the iterations, against the grain-scale variation along x it leaves out anyway.
  void set_coefficients(const Eigen::VectorXd& coef);
  static constexpr double kRefactorDrift = 0.1;
  // The x-mean coefficients the solver was factored at (empty before the first), and the
  // refactorisation from them, for a restart to continue with the same bits.
  std::vector<double> reference() const {
    return std::vector<double>(coef_mean_.begin(), coef_mean_.end());
  }
  void set_reference(const std::vector<double>& mean);
  long factorisations() const { return factorisations_; }
  // Solves D diag(coef) G phi = r (r cell-sized and made compatible: its volume-weighted mean
  // is removed and returned in `incompatibility`). Returns CG iterations (0 for the direct path).
  int solve(Eigen::VectorXd r, Eigen::VectorXd& phi, double& incompatibility);
  double tolerance = 1e-13;

 private:
  const MacOperators& ops_;
  Eigen::VectorXd coef_, coef_mean_;
  bool uniform_ = false;
  PoissonOperator full_operator_;  // with the pin
  PoissonOperator mean_operator_;  // of the x-averaged coefficients, without
  PoissonStencil stencil_;         // the full operator's values, as products
  PeriodicXSolver pre_;
  SmoothedModePreconditioner smoothed_;
  Eigen::VectorXd dir_, q_, z_;  // conjugate gradients' work vectors
  static constexpr int kMaxIterations = 2000;
  double pin_ = 0;
  long factorisations_ = 0;
  void factor(const Eigen::VectorXd& mean);
};

}  // namespace bedshear
