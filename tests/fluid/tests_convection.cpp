// Convection in divergence form: it moves momentum and makes none, and it vanishes for the
// unidirectional, x-invariant flows of the Couette and duct checks.
#include <gtest/gtest.h>

#include <random>

#include "fluid/Convection.hpp"

namespace bedshear {
namespace {

struct Fields {
  MacOperators ops;
  Eigen::VectorXd u, alpha_f, alpha_c;
  explicit Fields(bool periodic_y)
      : ops(Grid::box({0, 0, 0}, {0.1, 0.04, 0.03}, 7, 6, 5, 3.0, periodic_y)) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> r(-1, 1);
    u.resize(static_cast<Eigen::Index>(ops.lay.size));
    for (auto& x : u) x = 0.1 * r(rng);
    alpha_c.resize(static_cast<Eigen::Index>(ops.lay.cells()));
    for (auto& a : alpha_c) a = 0.7 + 0.3 * r(rng);
    alpha_f = Eigen::VectorXd::Ones(u.size()) -
              ops.from_centres * (Eigen::VectorXd::Ones(alpha_c.size()) - alpha_c);
  }
  // Sum over the unknowns of component a of V * div(alpha u u): the rate of change of momentum.
  double momentum_rate(int a) const {
    Convection c(ops);
    c.set_alpha(alpha_f, alpha_c);
    Eigen::VectorXd out;
    c.apply(u, out);
    return ops.volume.segment(ops.begin(a), ops.length(a))
        .dot(out.segment(ops.begin(a), ops.length(a)));
  }
  // Scale of the terms that cancel: sum of V |u|^2 / h.
  double scale() const { return ops.volume.dot(u.cwiseAbs2()) / (0.03 / 5); }
};

TEST(FluidConvection, ConservesMomentumAlongPeriodicDirections) {
  const Fields x(false);
  EXPECT_LT(std::abs(x.momentum_rate(0)), 1e-14 * x.scale());
  const Fields xy(true);
  EXPECT_LT(std::abs(xy.momentum_rate(0)), 1e-14 * xy.scale());
  EXPECT_LT(std::abs(xy.momentum_rate(1)), 1e-14 * xy.scale());
  // The walled direction is not conserved (the walls push): the check above is not vacuous.
  EXPECT_GT(std::abs(xy.momentum_rate(2)), 1e-6 * xy.scale());
}

TEST(FluidConvection, VanishesForUnidirectionalFlowUniformInX) {
  Fields f(false);
  f.u.setZero();
  for (std::size_t r = 0; r < f.ops.lay.block(0); ++r) {
    const auto c = f.ops.lay.where(0, r);
    f.u[static_cast<Eigen::Index>(r)] = 0.01 * (1 + c[1]) * (2 + c[2] * c[2]);
  }
  Convection c(f.ops);
  c.set_alpha(Eigen::VectorXd::Ones(f.u.size()), Eigen::VectorXd::Ones(f.alpha_c.size()));
  Eigen::VectorXd out;
  c.apply(f.u, out);
  EXPECT_EQ(out.cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace bedshear
