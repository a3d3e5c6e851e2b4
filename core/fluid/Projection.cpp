#include "fluid/Projection.hpp"

#include <Eigen/IterativeLinearSolvers>

#include "common/Error.hpp"

namespace bedshear {

namespace {

// Adapts the periodic-x solver to Eigen's preconditioner concept.
class ModePreconditioner {
 public:
  using StorageIndex = int;
  ModePreconditioner() = default;
  template <class M>
  ModePreconditioner& analyzePattern(const M&) {
    return *this;
  }
  template <class M>
  ModePreconditioner& factorize(const M&) {
    return *this;
  }
  template <class M>
  ModePreconditioner& compute(const M&) {
    return *this;
  }
  template <class R>
  Eigen::VectorXd solve(const R& b) const {
    Eigen::VectorXd in = b, out(in.size());
    solver->solve(in.data(), out.data());
    return out;
  }
  Eigen::ComputationInfo info() const { return Eigen::Success; }
  const PeriodicXSolver* solver = nullptr;
};

}  // namespace

void Projection::set_coefficients(const Eigen::VectorXd& coef) {
  if (coef_.size() == coef.size() && coef_ == coef) return;
  coef_ = coef;
  // x-average per line of each component block.
  const int nx = ops_.lay.n[0];
  Eigen::VectorXd mean(coef.size());
  for (int a = 0; a < 3; ++a) {
    Eigen::Map<const Eigen::MatrixXd> c(coef.data() + ops_.begin(a), nx, ops_.length(a) / nx);
    Eigen::Map<Eigen::MatrixXd> m(mean.data() + ops_.begin(a), nx, ops_.length(a) / nx);
    m = c.colwise().mean().replicate(nx, 1);
  }
  uniform_ = (mean - coef).cwiseAbs().maxCoeff() <= 1e-14 * coef.cwiseAbs().maxCoeff();
  if (coef_mean_.size() != mean.size() || coef_mean_ != mean) {
    coef_mean_ = mean;
    const SpMat& Sm = mean_operator_.assemble(mean);
    pin_ = Sm.coeff(0, 0);
    pre_.factor(Sm, nx, ops_.lay.cells() / nx, pin_);  // the solver adds the pin itself
  }
  if (!uniform_) full_operator_.assemble(coef, pin_);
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
  Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, ModePreconditioner> cg;
  cg.preconditioner().solver = &pre_;
  cg.setTolerance(tolerance);
  cg.setMaxIterations(2000);
  cg.compute(full_operator_.matrix());
  phi = cg.solve(r);
  if (cg.info() != Eigen::Success)
    throw NumericalError("fluid: pressure projection did not converge (CG error " +
                         std::to_string(cg.error()) + " after " + std::to_string(cg.iterations()) +
                         " iterations)");
  return static_cast<int>(cg.iterations());
}

}  // namespace bedshear
