// Discrete operators of the staggered grid against identities they must satisfy exactly.
#include <array>
#include <cstring>

#include <gtest/gtest.h>

#include "fluid/MacOperators.hpp"
#include "fluid/PeriodicXSolver.hpp"
#include "fluid/PoissonOperator.hpp"
#include "fluid/Projection.hpp"
#include "fluid/ViscousStencil.hpp"

namespace bedshear {
namespace {

Grid paper_grid(int nx, int ny, int nz, double stretch = 1, bool py = false) {
  return Grid::box({0, 0, 0}, {0.1, 0.04, 0.03}, nx, ny, nz, stretch, py);
}

TEST(FluidOperators, DivergenceIsMinusGradientTranspose) {
  const MacOperators ops(paper_grid(6, 5, 4, 3.0));
  const SpMat R = ops.D + SpMat(ops.G.transpose()) * ops.volume.asDiagonal();
  EXPECT_LT(R.cwiseAbs().sum(), 1e-18);
  // Divergence of a constant field along periodic x is zero; of the gradient of a constant too.
  Eigen::VectorXd ones = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(ops.lay.cells()));
  EXPECT_LT((ops.G * ones).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(FluidOperators, ViscousMatrixSymmetricAndExactForLinearProfile) {
  const MacOperators ops(paper_grid(3, 4, 7, 5.0));
  const SpMat K = ops.K;
  EXPECT_LT((K - SpMat(K.transpose())).cwiseAbs().sum(), 1e-15 * K.cwiseAbs().sum());
  // u = z / H along x has zero Laplacian with the lid at 1 and the bottom at 0 (no side walls
  // would be needed for that: use periodic y).
  const MacOperators op2(paper_grid(3, 4, 7, 5.0, true));
  Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(op2.lay.size));
  for (std::size_t f = 0; f < op2.lay.block(0); ++f)
    u[static_cast<Eigen::Index>(f)] = op2.lay.centre(2, op2.lay.where(0, f)[2]) / 0.03;
  const Eigen::VectorXd r = op2.K * u - op2.lid_K;
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-13 * op2.K.diagonal().maxCoeff());
}

// Odd and even nx (the even ones have a Nyquist mode, the folded line a middle point), one and two
// cells (no sine mode) and the paper's 42.
TEST(FluidOperators, PeriodicXSolverInvertsItsOperator) {
  for (const int nx : {1, 2, 3, 7, 8, 42}) {
    const MacOperators ops(paper_grid(nx, 5, 6, 2.0));
    const Eigen::Index n = ops.length(1);
    SpMat M = 0.3 * SpMat(ops.K.block(ops.begin(1), ops.begin(1), n, n));
    M += SpMat(ops.volume.segment(ops.begin(1), n).asDiagonal());
    PeriodicXSolver s;
    s.factor(M, nx, ops.lay.lines(1));
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1, 2).array().sin();
    Eigen::VectorXd x(n);
    s.solve(b.data(), x.data());
    EXPECT_LT((M * x - b).norm(), 1e-12 * b.norm()) << "nx " << nx;
  }
}

TEST(FluidOperators, ProjectionSatisfiesVariableAlphaContinuity) {
  const MacOperators ops(paper_grid(8, 6, 10, 2.0));
  const auto C = static_cast<Eigen::Index>(ops.lay.cells());
  const auto N = static_cast<Eigen::Index>(ops.lay.size);
  // A bed-like alpha varying in x and z, a random predicted velocity and d(alpha)/dt with zero
  // total (grain volume is conserved).
  Eigen::VectorXd alpha(C), dadt(C);
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 8; ++i) {
        const auto c = static_cast<Eigen::Index>(ops.lay.cell(i, j, k));
        alpha[c] = k < 5 ? 0.45 + 0.05 * std::sin(i + 2.0 * j) : 1.0;
        dadt[c] = k < 5 ? 0.01 * std::cos(3.0 * i + j) : 0.0;
      }
  dadt.array() -= dadt.dot(ops.cell_volume) / ops.cell_volume.sum();
  const Eigen::VectorXd af = ops.to_faces * alpha;
  Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(N, 0, 50).array().sin() * 0.1;
  Projection P(ops);
  P.set_coefficients(af);
  Eigen::VectorXd phi;
  double incompat = 0;
  const double s = 1e-4 / 931;
  const int it =
      P.solve((ops.D * af.cwiseProduct(u) + ops.cell_volume.cwiseProduct(dadt)) / s, phi, incompat);
  EXPECT_GT(it, 0);  // non-uniform along x: conjugate gradients
  u -= s * ops.G * phi;
  const Eigen::VectorXd res = dadt + (ops.D * af.cwiseProduct(u)).cwiseQuotient(ops.cell_volume);
  EXPECT_LT(res.cwiseAbs().maxCoeff(), 1e-9);  // against a divergence of O(100) 1/s before
  EXPECT_LT(std::abs(incompat * s), 1e-12);    // returned in the units of the scaled rhs
}

}  // namespace
}  // namespace bedshear

namespace bedshear {
namespace {

// The stencil form of nu V^-1 K equals the sparse product on every kind of grid the solver
// meets: stretched, periodic y, one and two cells along a periodic direction.
TEST(FluidOperators, ViscousStencilEqualsTheSparseProduct) {
  struct Case {
    int nx, ny, nz;
    double stretch;
    bool py;
  };
  for (const Case c :
       {Case{6, 5, 4, 3.0, false}, Case{7, 4, 6, 1.0, true}, Case{1, 16, 15, 1.0, false},
        Case{2, 2, 15, 4.0, true}, Case{3, 1, 5, 2.0, true}}) {
    const MacOperators ops(paper_grid(c.nx, c.ny, c.nz, c.stretch, c.py));
    const Eigen::VectorXd s = 7e-4 * ops.volume.cwiseInverse();
    const ViscousStencil::RowMat scaled = SpMat(s.asDiagonal() * ops.K);
    const ViscousStencil st(ops.lay, scaled);
    const Eigen::VectorXd v = Eigen::VectorXd::Random(static_cast<Eigen::Index>(ops.lay.size));
    Eigen::VectorXd out(v.size());
    st.apply(v.data(), out.data());
    const Eigen::VectorXd ref = scaled * v;
    EXPECT_LT((out - ref).cwiseAbs().maxCoeff(), 1e-14 * ref.cwiseAbs().maxCoeff())
        << c.nx << "x" << c.ny << "x" << c.nz;
  }
}

// The in-place assembly is speed work: it must give the sparse product's bits, pin included.
TEST(FluidOperators, PoissonAssemblyHasTheBitsOfTheSparseProduct) {
  for (const bool py : {false, true}) {
    const MacOperators ops(paper_grid(7, 4, 6, 3.0, py));
    PoissonOperator full(ops, true), plain(ops, false);
    for (int round = 0; round < 3; ++round) {
      const Eigen::VectorXd coef =
          (Eigen::VectorXd::Random(static_cast<Eigen::Index>(ops.lay.size)).array() + 1.5).matrix();
      const double pin = 0.7 + round;
      for (const auto& [op, p] : {std::pair{&full, pin}, std::pair{&plain, 0.0}}) {
        const SpMat& S = op->assemble(coef, p);
        const SpMat R = PoissonOperator::reference(ops, coef, p);
        ASSERT_EQ(S.nonZeros(), R.nonZeros());
        for (Eigen::Index j = 0; j < R.outerSize(); ++j)
          for (SpMat::InnerIterator it(R, j); it; ++it)
            ASSERT_EQ(S.coeff(it.row(), it.col()), it.value())
                << "py " << py << " entry " << it.row() << "," << it.col();
      }
    }
  }
}

// A solver refactored in place (the symbolic analysis kept) solves with a fresh one's bits.
TEST(FluidOperators, PeriodicXSolverRefactorsWithAFreshSolversBits) {
  const MacOperators ops(paper_grid(7, 5, 6, 2.0));
  const Eigen::Index n = ops.length(1);
  const SpMat K = ops.K.block(ops.begin(1), ops.begin(1), n, n);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1, 2).array().sin();
  PeriodicXSolver kept;
  for (const double g : {0.3, 1.7, 0.05}) {
    SpMat M = g * K;
    M += SpMat(ops.volume.segment(ops.begin(1), n).asDiagonal());
    kept.factor(M, 7, ops.lay.lines(1), g);
    PeriodicXSolver fresh;
    fresh.factor(M, 7, ops.lay.lines(1), g);
    Eigen::VectorXd x(n), y(n);
    kept.solve(b.data(), x.data());
    fresh.solve(b.data(), y.data());
    for (Eigen::Index i = 0; i < n; ++i) ASSERT_EQ(x[i], y[i]) << "g " << g << " entry " << i;
  }
}

// The interleaved solve of every mode at once against one Eigen solve per mode: the same bits, on
// the paper's projection operator (pinned, x-averaged bed-like coefficients, 42 x 16 x 15) and on
// an odd nx (no Nyquist mode), with zeros in the right-hand side (Eigen skips their columns).
TEST(FluidOperators, PeriodicXSolverInterleavedModesGiveThePerModeBits) {
  for (const auto& [nx, ny, nz] : {std::array{42, 16, 15}, std::array{7, 5, 6}}) {
    const MacOperators ops(paper_grid(nx, ny, nz, 2.0));
    const auto C = static_cast<Eigen::Index>(ops.lay.cells());
    Eigen::VectorXd coef(static_cast<Eigen::Index>(ops.lay.size));
    for (int a = 0; a < 3; ++a)  // uniform along x, as the projection's x-averaged ones
      for (Eigen::Index f = 0; f < ops.length(a); ++f)
        coef[ops.begin(a) + f] = 0.4 + 0.3 * std::sin(0.37 * static_cast<double>(f / nx) + a);
    PoissonOperator op(ops, false);
    const SpMat& S = op.assemble(coef);
    PeriodicXSolver s;
    s.factor(S, nx, static_cast<std::size_t>(C / nx), S.coeff(0, 0));
    Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(C, -1, 2).array().sin();
    for (Eigen::Index c = 0; c < C; c += 5) b[c] = 0;
    Eigen::VectorXd x(C), y(C);
    s.solve(b.data(), x.data());
    s.solve_per_mode(b.data(), y.data());
    ASSERT_EQ(0, std::memcmp(x.data(), y.data(), sizeof(double) * static_cast<std::size_t>(C)))
        << "nx " << nx << ": max difference " << (x - y).cwiseAbs().maxCoeff();
  }
}

}  // namespace
}  // namespace bedshear
