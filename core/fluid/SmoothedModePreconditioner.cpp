#include "fluid/SmoothedModePreconditioner.hpp"

namespace bedshear {

void SmoothedModePreconditioner::bind(const PeriodicXSolver& mean, const PoissonStencil& S) {
  mean_ = &mean;
  S_ = &S;
  const std::vector<double>& d = S.absolute_row_sums();
  sweep_ = kOmega * Eigen::Map<const Eigen::VectorXd>(d.data(), static_cast<Eigen::Index>(d.size()))
                        .cwiseInverse();
}

void SmoothedModePreconditioner::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
  // z1 = W r; z2 = z1 + M^-1 (r - S z1); z = z2 + W (r - S z2), with r - S z2 = t - S c.
  z = sweep_.cwiseProduct(r);
  t_.resize(r.size());
  S_->residual(r.data(), z.data(), t_.data());
  c_.resize(r.size());
  mean_->solve(t_.data(), c_.data());
  z += c_;
  S_->residual(t_.data(), c_.data(), t_.data());
  z += sweep_.cwiseProduct(t_);
}

}  // namespace bedshear
