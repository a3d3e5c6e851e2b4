#include "fluid/Projection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/Error.hpp"

namespace bedshear {

void Projection::set_coefficients(const Eigen::VectorXd& coef) {
  if (coef_.size() == coef.size() && coef_ == coef) return;
  coef_ = coef;
  const Eigen::VectorXd mean = ops_.x_average(coef);
  uniform_ = (mean - coef).cwiseAbs().maxCoeff() <= 1e-14 * coef.cwiseAbs().maxCoeff();
  // The direct solve needs the operator of exactly these coefficients; conjugate gradients only
  // need a preconditioner near them.
  bool refactor = coef_mean_.size() != mean.size();
  if (!refactor && uniform_) refactor = coef_mean_ != mean;
  if (!refactor && !uniform_)
    refactor =
        ((mean - coef_mean_).array().abs() > kRefactorDrift * coef_mean_.array().abs()).any();
  if (refactor) factor(mean);
  if (!uniform_) {
    stencil_.set(full_operator_.assemble(coef, pin_), pin_);
    smoothed_.bind(pre_, stencil_);
  }
}

void Projection::factor(const Eigen::VectorXd& mean) {
  coef_mean_ = mean;
  const SpMat& Sm = mean_operator_.assemble(mean);
  pin_ = Sm.coeff(0, 0);
  const int nx = ops_.lay.n[0];
  pre_.factor(Sm, nx, ops_.lay.cells() / static_cast<std::size_t>(nx), pin_);  // adds the pin
  ++factorisations_;
}

void Projection::set_reference(const std::vector<double>& mean) {
  coef_ = Eigen::VectorXd();  // the next set_coefficients assembles
  if (mean.empty()) {
    coef_mean_ = Eigen::VectorXd();
    return;
  }
  if (mean.size() != ops_.lay.size)
    throw InputError("checkpoint", "fluid/projection_reference does not match the grid",
                     "restart with the same fluid.cells and domain");
  factor(Eigen::Map<const Eigen::VectorXd>(mean.data(), static_cast<Eigen::Index>(mean.size())));
}

int Projection::solve(Eigen::VectorXd r, Eigen::VectorXd& phi, double& incompatibility) {
  incompatibility = r.sum() / ops_.cell_volume.sum();
  r -= incompatibility * ops_.cell_volume;
  r = -r;  // S = -D diag G
  phi.resize(r.size());
  if (uniform_) {
    pre_.solve(r.data(), phi.data());
    return 0;
  }
  // Preconditioned conjugate gradients: Eigen's algorithm and stopping rule (|r|^2 below
  // tol^2 |b|^2, iterations counted as Eigen counts them) on the stencil's products.
  phi.setZero(r.size());
  const double rhs2 = r.squaredNorm();
  if (rhs2 == 0) return 0;
  if (!std::isfinite(rhs2))
    throw NumericalError(
        "fluid: the pressure projection's right-hand side is not finite (the "
        "predicted velocity or d(alpha)/dt diverged)");
  const double threshold =
      std::max(tolerance * tolerance * rhs2, std::numeric_limits<double>::min());
  Eigen::VectorXd& res = r;  // from phi = 0
  q_.resize(r.size());
  smoothed_.apply(res, dir_);
  double abs_new = res.dot(dir_);
  double res2 = rhs2;
  for (int i = 0; i < kMaxIterations; ++i) {
    stencil_.product(dir_.data(), q_.data());
    const double step = abs_new / dir_.dot(q_);
    phi += step * dir_;
    res -= step * q_;
    res2 = res.squaredNorm();
    if (res2 < threshold) return i;
    smoothed_.apply(res, z_);
    const double abs_old = abs_new;
    abs_new = res.dot(z_);
    dir_ = z_ + (abs_new / abs_old) * dir_;
  }
  throw NumericalError("fluid: pressure projection did not converge (CG error " +
                       std::to_string(std::sqrt(res2 / rhs2)) + " after " +
                       std::to_string(kMaxIterations) + " iterations)");
}

}  // namespace bedshear
