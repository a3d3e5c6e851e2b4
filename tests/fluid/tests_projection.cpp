// The projection's conjugate gradients and their preconditioner on a settled bed's coefficients.
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <Eigen/IterativeLinearSolvers>

#include "common/Error.hpp"
#include "fluid/MacOperators.hpp"
#include "fluid/PeriodicXSolver.hpp"
#include "fluid/PoissonOperator.hpp"
#include "fluid/PoissonStencil.hpp"
#include "fluid/Projection.hpp"
#include "fluid/SmoothedModePreconditioner.hpp"

namespace bedshear {
namespace {

// The paper's mesh with a bed in its lower half: alpha drawn per cell in [0.3, 0.6] (cells about
// a grain wide see whole grains or gaps), liquid above, and the face coefficient alpha_f c with
// the drag's response c = 1 / (1 + dt K / (rho alpha)) of a Carman-Kozeny-like K.
struct Bed {
  MacOperators ops{Grid::box({0, 0, 0}, {0.1, 0.04, 0.03}, 42, 16, 15, 1.0, false)};
  Eigen::VectorXd coef, rhs;
  Bed() {
    const auto C = static_cast<Eigen::Index>(ops.lay.cells());
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.3, 0.6), s(-1, 1);
    Eigen::VectorXd alpha(C);
    rhs.resize(C);
    for (int k = 0; k < 15; ++k)
      for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 42; ++i) {
          const auto c = static_cast<Eigen::Index>(ops.lay.cell(i, j, k));
          alpha[c] = k < 7 ? u(rng) : 1.0;
          rhs[c] = s(rng);
        }
    const Eigen::VectorXd af = ops.to_faces * alpha;
    coef = af.array() / (1 + 40 * (1 - af.array()).square() / af.array().cube());
  }
  // The x-averaged solver as Projection builds it; returns its pin.
  double factor_mean(PeriodicXSolver& M) const {
    const int nx = ops.lay.n[0];
    const Eigen::VectorXd mean = ops.x_average(coef);
    PoissonOperator mean_op(ops, false);
    const double pin = mean_op.assemble(mean).coeff(0, 0);
    M.factor(mean_op.matrix(), nx, ops.lay.cells() / static_cast<std::size_t>(nx), pin);
    return pin;
  }
};

TEST(SmoothedModePreconditioner, IsSymmetricAndPositiveOnABed) {
  Bed bed;
  PoissonOperator full(bed.ops, true);
  PeriodicXSolver M;
  const double pin = bed.factor_mean(M);
  const SpMat& S = full.assemble(bed.coef, pin);
  PoissonStencil stencil(bed.ops.lay, S);
  stencil.set(S, pin);
  SmoothedModePreconditioner B;
  B.bind(M, stencil);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0, 1);
  for (int round = 0; round < 5; ++round) {
    Eigen::VectorXd x(bed.rhs.size()), y(bed.rhs.size()), Bx, By;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      x[i] = n(rng);
      y[i] = n(rng);
    }
    B.apply(x, Bx);
    B.apply(y, By);
    EXPECT_NEAR(x.dot(By), y.dot(Bx), 1e-12 * x.norm() * By.norm()) << "round " << round;
    EXPECT_GT(x.dot(Bx), 0) << "round " << round;
  }
}

// Positive definite where the pin dominates a row: the first line's cells with coefficients a
// twentieth of the rest, so their diagonal is a fraction of the pin (x-mean of the first line).
// There a sweep over the plain diagonal would not contract (its 2/3 D^-1 S reaches 2 or more);
// over the absolute row sums it does, and every eigenvalue of B stays positive.
TEST(SmoothedModePreconditioner, StaysPositiveDefiniteWhereThePinDominatesARow) {
  const MacOperators ops(Grid::box({0, 0, 0}, {0.1, 0.04, 0.03}, 8, 4, 4, 1.0, false));
  const auto C = static_cast<Eigen::Index>(ops.lay.cells());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.3, 1.0);
  Eigen::VectorXd coef(static_cast<Eigen::Index>(ops.lay.size));
  for (Eigen::Index f = 0; f < coef.size(); ++f) coef[f] = u(rng);
  // Faces of the first line's cells: those the operator's first nx rows reach.
  const SpMat Dt = ops.D.transpose();
  for (int i = 0; i < ops.lay.n[0]; ++i)
    for (SpMat::InnerIterator it(Dt, i); it; ++it) coef[it.row()] *= 0.05;
  // A pin of the x-mean of the unscaled coefficients' first diagonal entry, as a large one.
  PoissonOperator mean_op(ops, false), full(ops, true);
  const int nx = ops.lay.n[0];
  const Eigen::VectorXd mean = ops.x_average(coef);
  const double pin = 20 * mean_op.assemble(mean).coeff(0, 0);
  PeriodicXSolver M;
  M.factor(mean_op.matrix(), nx, ops.lay.cells() / static_cast<std::size_t>(nx), pin);
  const SpMat& S = full.assemble(coef, pin);
  const Eigen::MatrixXd Sd = S.toDense();
  // The hazard is there: 2/3 of the plain diagonal's inverse times S reaches 2.
  const Eigen::VectorXd isd = Sd.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd plain = (2.0 / 3.0) * isd.asDiagonal() * Sd * isd.asDiagonal();
  ASSERT_GE(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(plain).eigenvalues().maxCoeff(), 2.0);
  PoissonStencil stencil(ops.lay, S);
  stencil.set(S, pin);
  // The sweep itself contracts: w over the absolute row sums, times S, stays below 2.
  const Eigen::VectorXd isa =
      Eigen::Map<const Eigen::VectorXd>(stencil.absolute_row_sums().data(), C)
          .cwiseSqrt()
          .cwiseInverse();
  const Eigen::MatrixXd l1 =
      SmoothedModePreconditioner::kOmega * isa.asDiagonal() * Sd * isa.asDiagonal();
  EXPECT_LT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(l1).eigenvalues().maxCoeff(), 2.0);
  SmoothedModePreconditioner B;
  B.bind(M, stencil);
  Eigen::MatrixXd Bd(C, C);
  Eigen::VectorXd e = Eigen::VectorXd::Zero(C), col;
  for (Eigen::Index j = 0; j < C; ++j) {
    e[j] = 1;
    B.apply(e, col);
    Bd.col(j) = col;
    e[j] = 0;
  }
  EXPECT_LT((Bd - Bd.transpose()).cwiseAbs().maxCoeff(), 1e-12 * Bd.cwiseAbs().maxCoeff());
  const Eigen::MatrixXd Bs = 0.5 * (Bd + Bd.transpose());
  const Eigen::VectorXd lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Bs).eigenvalues();
  EXPECT_GT(lambda.minCoeff(), 0) << "largest " << lambda.maxCoeff();
}

// The plain x-averaged solve as CG's preconditioner: the reference for the iteration count.
struct PlainMode {
  using StorageIndex = int;
  template <class M>
  PlainMode& analyzePattern(const M&) {
    return *this;
  }
  template <class M>
  PlainMode& factorize(const M&) {
    return *this;
  }
  template <class M>
  PlainMode& compute(const M&) {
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

TEST(SmoothedModePreconditioner, HalvesTheIterationsOfASettledBed) {
  Bed bed;
  Projection P(bed.ops);
  P.set_coefficients(bed.coef);
  Eigen::VectorXd phi;
  double incompat = 0;
  const int smoothed = P.solve(bed.rhs, phi, incompat);

  // The same system by hand, with the plain preconditioner.
  PoissonOperator full(bed.ops, true);
  PeriodicXSolver M;
  const double pin = bed.factor_mean(M);
  Eigen::VectorXd r = bed.rhs;
  r -= (r.sum() / bed.ops.cell_volume.sum()) * bed.ops.cell_volume;
  Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, PlainMode> cg;
  cg.preconditioner().solver = &M;
  cg.setTolerance(P.tolerance);
  cg.setMaxIterations(2000);
  cg.compute(full.assemble(bed.coef, pin));
  const Eigen::VectorXd ref = -cg.solve(r);  // Projection solves with -r
  ASSERT_EQ(cg.info(), Eigen::Success);
  const int plain = static_cast<int>(cg.iterations());

  RecordProperty("smoothed", smoothed);
  RecordProperty("plain", plain);
  EXPECT_LE(smoothed, 0.6 * plain) << "smoothed " << smoothed << ", plain " << plain;
  // Both meet the same relative tolerance on the same system.
  EXPECT_LT((phi - ref).norm(), 1e-10 * ref.norm());
}

// Residual of the projection's system for phi: S phi = -(r - its compatible part's removal).
double relative_residual(const MacOperators& ops, const Eigen::VectorXd& coef, double pin,
                         Eigen::VectorXd r, const Eigen::VectorXd& phi) {
  r -= (r.sum() / ops.cell_volume.sum()) * ops.cell_volume;
  PoissonOperator full(ops, true);
  return (full.assemble(coef, pin) * phi + r).norm() / r.norm();
}

TEST(Projection, RefactorsItsPreconditionerOnlyWhenTheMeanDrifts) {
  Bed bed;
  Projection P(bed.ops);
  Eigen::VectorXd phi;
  double incompat = 0;
  P.set_coefficients(bed.coef);
  EXPECT_EQ(P.factorisations(), 1);
  // Within the drift allowed: the stale solver still preconditions to the full tolerance.
  const double within = 1 + 0.5 * Projection::kRefactorDrift;
  P.set_coefficients(within * bed.coef);
  EXPECT_EQ(P.factorisations(), 1);
  const int it = P.solve(bed.rhs, phi, incompat);
  EXPECT_GT(it, 0);
  Projection fresh(bed.ops);
  fresh.set_coefficients(within * bed.coef);
  Eigen::VectorXd phi_fresh;
  const int it_fresh = fresh.solve(bed.rhs, phi_fresh, incompat);
  EXPECT_LE(it, it_fresh + 2) << "stale " << it << ", fresh " << it_fresh;
  EXPECT_LT((phi - phi_fresh).norm(), 1e-10 * phi_fresh.norm());
  // Beyond it on some face: refactored.
  Eigen::VectorXd moved = within * bed.coef;
  moved.head(bed.ops.lay.n[0]) *= 1 + 2 * Projection::kRefactorDrift;
  P.set_coefficients(moved);
  EXPECT_EQ(P.factorisations(), 2);
}

// Uniform along x the x-averaged solve is the solve: refactored on any change, exact.
TEST(Projection, UniformCoefficientsAreSolvedExactlyAfterAnyChange) {
  Bed bed;
  const int nx = bed.ops.lay.n[0];
  Eigen::VectorXd coef(bed.coef.size());
  for (Eigen::Index f = 0; f < coef.size(); ++f)
    coef[f] = 0.5 + 0.4 * std::sin(0.1 * static_cast<double>(f / nx));
  Projection P(bed.ops);
  Eigen::VectorXd phi;
  double incompat = 0;
  for (const double scale : {1.0, 1.0001, 1.01}) {
    P.set_coefficients(scale * coef);
    EXPECT_EQ(P.solve(bed.rhs, phi, incompat), 0) << "scale " << scale;
    PoissonOperator mean_op(bed.ops, false);
    const double pin = mean_op.assemble(scale * coef).coeff(0, 0);
    EXPECT_LT(relative_residual(bed.ops, scale * coef, pin, bed.rhs, phi), 1e-12)
        << "scale " << scale;
  }
  EXPECT_EQ(P.factorisations(), 3);
}

// A restart hands the factored mean over: the continuation solves with the same bits.
TEST(Projection, ContinuesWithTheSameBitsFromItsReference) {
  Bed bed;
  Projection run(bed.ops);
  run.set_coefficients(bed.coef);
  const double within = 1 + 0.5 * Projection::kRefactorDrift;
  Projection restarted(bed.ops);
  restarted.set_reference(run.reference());
  Eigen::VectorXd a, b;
  double ia = 0, ib = 0;
  run.set_coefficients(within * bed.coef);
  restarted.set_coefficients(within * bed.coef);
  EXPECT_EQ(restarted.factorisations(), 1);
  run.solve(bed.rhs, a, ia);
  restarted.solve(bed.rhs, b, ib);
  ASSERT_EQ(a.size(), b.size());
  for (Eigen::Index i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "entry " << i;
  EXPECT_THROW(restarted.set_reference(std::vector<double>(3, 1.0)), InputError);
}

// A diverged prediction reaches the projection as a non-finite right-hand side: named at once,
// not after the iteration limit.
TEST(Projection, NonFiniteRightHandSideIsNamed) {
  Bed bed;
  Projection P(bed.ops);
  P.set_coefficients(bed.coef);
  Eigen::VectorXd r = bed.rhs, phi;
  r[17] = std::numeric_limits<double>::quiet_NaN();
  double incompat = 0;
  try {
    P.solve(r, phi, incompat);
    FAIL() << "solved a right-hand side with a NaN";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
}

// The stencil equals the sparse product on every kind of grid the projection meets: one and two
// cells along a periodic direction (two: both neighbours one cell), walls, periodic y, stretched
// z, the pin on and off, and the paper's mesh.
TEST(PoissonStencil, EqualsTheSparseProduct) {
  struct Case {
    int nx, ny, nz;
    double stretch;
    bool py;
  };
  for (const Case c :
       {Case{6, 5, 4, 3.0, false}, Case{7, 4, 6, 1.0, true}, Case{1, 6, 5, 1.0, false},
        Case{2, 2, 5, 4.0, true}, Case{3, 1, 5, 2.0, true}, Case{2, 1, 1, 1.0, false},
        Case{42, 16, 15, 1.0, false}}) {
    const MacOperators ops(
        Grid::box({0, 0, 0}, {0.1, 0.04, 0.03}, c.nx, c.ny, c.nz, c.stretch, c.py));
    PoissonOperator full(ops, true);
    PoissonStencil stencil(ops.lay, full.matrix());
    const auto C = static_cast<Eigen::Index>(ops.lay.cells());
    for (const double pin : {0.0, 2.5}) {
      const Eigen::VectorXd coef =
          (Eigen::VectorXd::Random(static_cast<Eigen::Index>(ops.lay.size)).array() + 1.5).matrix();
      const SpMat& S = full.assemble(coef, pin);
      stencil.set(S, pin);
      const Eigen::VectorXd x = Eigen::VectorXd::Random(C), a = Eigen::VectorXd::Random(C);
      Eigen::VectorXd Sx(C), r(C);
      stencil.product(x.data(), Sx.data());
      stencil.residual(a.data(), x.data(), r.data());
      const Eigen::VectorXd ref = S * x;
      const double scale =
          (S.cwiseAbs() * Eigen::VectorXd::Ones(C)).maxCoeff() * x.cwiseAbs().maxCoeff();
      const std::string at = std::to_string(c.nx) + "x" + std::to_string(c.ny) + "x" +
                             std::to_string(c.nz) + " pin " + std::to_string(pin);
      EXPECT_LT((Sx - ref).cwiseAbs().maxCoeff(), 1e-14 * scale) << at;
      EXPECT_LT((r - (a - ref)).cwiseAbs().maxCoeff(), 1e-14 * scale) << at;
      const Eigen::VectorXd abs_sums = Eigen::RowVectorXd::Ones(C) * S.cwiseAbs();
      for (Eigen::Index i = 0; i < C; ++i) {
        const auto u = static_cast<std::size_t>(i);
        ASSERT_EQ(stencil.diagonal()[u], S.coeff(i, i)) << at;
        ASSERT_NEAR(stencil.absolute_row_sums()[u], abs_sums[i], 1e-14 * abs_sums[i]) << at;
      }
    }
  }
}

TEST(PoissonStencil, RefusesAnOperatorThatIsNotSevenPoint) {
  const MacOperators ops(Grid::box({0, 0, 0}, {0.1, 0.04, 0.03}, 4, 3, 3, 1.0, false));
  PoissonOperator full(ops, true);
  SpMat S = full.matrix();
  S.coeffRef(20, 3) = 1.0;  // a coupling across the box
  S.coeffRef(3, 20) = 1.0;
  S.makeCompressed();
  EXPECT_THROW(PoissonStencil(ops.lay, S), Error);
}

}  // namespace
}  // namespace bedshear
