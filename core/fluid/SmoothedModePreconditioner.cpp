#include "fluid/SmoothedModePreconditioner.hpp"

#include "common/Error.hpp"

namespace bedshear {

namespace {
// out = a - S x, S symmetric: column j is row j, so each entry is one gathered sum.
void residual(const SpMat& S, const Eigen::VectorXd& a, const Eigen::VectorXd& x,
              Eigen::VectorXd& out) {
  const int* outer = S.outerIndexPtr();
  const int* inner = S.innerIndexPtr();
  const double* v = S.valuePtr();
  out.resize(a.size());
  for (Eigen::Index j = 0; j < S.outerSize(); ++j) {
    double sum = 0;
    for (int k = outer[j]; k < outer[j + 1]; ++k) sum += v[k] * x[inner[k]];
    out[j] = a[j] - sum;
  }
}
}  // namespace

void SmoothedModePreconditioner::bind(const PeriodicXSolver& mean, const SpMat& S) {
  if (!S.isCompressed()) throw Error("fluid: the preconditioner needs a compressed operator");
  mean_ = &mean;
  S_ = &S;
  sweep_ = kOmega * S.diagonal().cwiseInverse();
}

void SmoothedModePreconditioner::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
  // z1 = W r; z2 = z1 + M^-1 (r - S z1); z = z2 + W (r - S z2), with r - S z2 = t - S c.
  z = sweep_.cwiseProduct(r);
  residual(*S_, r, z, t_);
  c_.resize(r.size());
  mean_->solve(t_.data(), c_.data());
  z += c_;
  residual(*S_, t_, c_, t_);
  z += sweep_.cwiseProduct(t_);
}

}  // namespace bedshear
