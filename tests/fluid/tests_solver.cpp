// The solver on a three-dimensional flow: continuity every step, and exact restarts.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fluid/MacOperators.hpp"
#include "fluid/VansSolver.hpp"

namespace bedshear {
namespace {

// A paper-sized box, a lid, and a body force varying in x and y so that the flow is 3-D and the
// convection, projection and pressure all act; alpha varies in x and z and changes in time.
struct Forced {
  Grid g = Grid::box({0, 0, 0}, {0.1, 0.04, 0.03}, 12, 8, 8, 2.0);
  FluidField f;
  Forced() {
    f.grid = g;
    f.allocate();
    set_alpha(0);
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const Vec3 x = g.centre(i, j, k);
          f.explicit_force[g.index(i, j, k)] = {0, 0,
                                                2e4 * std::sin(2 * std::numbers::pi * x.x / 0.1) *
                                                    std::sin(std::numbers::pi * x.y / 0.04)};
        }
  }
  void set_alpha(double t) {
    f.alpha_prev = f.alpha;
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const Vec3 x = g.centre(i, j, k);
          f.alpha[g.index(i, j, k)] =
              x.z < 0.012 ? 0.45 + 0.05 * std::sin(2 * std::numbers::pi * x.x / 0.1 + 50 * t) : 1.0;
        }
  }
};

VansSolver make(const Grid& g, bool adaptive) {
  VansSettings s;
  s.integrator.adaptive = adaptive;
  return VansSolver(
      g, {931, 0.651}, [](double t) { return t < 0.0005 ? 0.534 : 0.106; }, s);
}

TEST(FluidSolver, ContinuityHoldsEveryStepWithMovingAlpha) {
  Forced F;
  VansSolver s = make(F.g, false);
  const double dt = 1e-4;
  for (int n = 0; n < 10; ++n) {
    F.set_alpha((n + 1) * dt);
    s.advance(n * dt, dt, &F.f);
    // d(alpha)/dt is O(10) 1/s here; the residual is the CG tolerance.
    EXPECT_LT(s.max_mass_residual(), 1e-8) << "step " << n;
    EXPECT_GT(s.projection_iterations(), 0);
  }
  EXPECT_GT(
      s.velocity().segment(s.operators().begin(2), s.operators().length(2)).cwiseAbs().maxCoeff(),
      1e-5);
}

void restart_is_exact(bool adaptive) {
  Forced F;
  const double dt = 1e-4;
  VansSolver a = make(F.g, adaptive);
  VansSolver::State mid;
  for (int n = 0; n < 8; ++n) {
    if (n == 4) mid = a.state();
    F.set_alpha((n + 1) * dt);
    a.advance(n * dt, dt, &F.f);
  }
  VansSolver b = make(F.g, adaptive);
  b.set_state(mid);
  F.set_alpha(4 * dt);
  for (int n = 4; n < 8; ++n) {
    F.set_alpha((n + 1) * dt);
    b.advance(n * dt, dt, &F.f);
  }
  ASSERT_EQ(a.velocity().size(), b.velocity().size());
  for (Eigen::Index i = 0; i < a.velocity().size(); ++i)
    ASSERT_EQ(a.velocity()[i], b.velocity()[i]);
  for (Eigen::Index i = 0; i < a.pressure().size(); ++i)
    ASSERT_EQ(a.pressure()[i], b.pressure()[i]);
}

TEST(FluidSolver, RestartIsBitForBitFixed) {
  restart_is_exact(false);
}
TEST(FluidSolver, RestartIsBitForBitAdaptive) {
  restart_is_exact(true);
}

TEST(FluidSolver, SameInputSameBits) {
  Forced F;
  VansSolver a = make(F.g, true), b = make(F.g, true);
  for (int n = 0; n < 3; ++n) {
    a.advance(n * 1e-4, 1e-4, &F.f);
    b.advance(n * 1e-4, 1e-4, &F.f);
  }
  EXPECT_TRUE(a.velocity() == b.velocity());
}

// The exchange terms and the views take the sums of several sparse products with one matrix in
// one pass: the same bits as the products, here on the faces' alpha and the averaged velocities.
TEST(FluidSolver, FusedPassesGiveThePlainProductsBits) {
  Forced F;
  for (std::size_t c = 0; c < F.f.beta.size(); ++c) {
    F.f.beta[c] = 50.0 * (1 + std::sin(0.3 * static_cast<double>(c)));
    F.f.beta_up[c] = {0.01 * std::cos(0.7 * static_cast<double>(c)), 0.02, -0.01};
  }
  VansSolver s = make(F.g, false);
  const MacOperators ops(F.g);
  const double dt = 1e-4;
  for (int n = 0; n < 3; ++n) {
    F.set_alpha((n + 1) * dt);
    s.advance(n * dt, dt, &F.f);
  }
  const auto C = static_cast<Eigen::Index>(F.g.cells());
  const Eigen::Map<const Eigen::VectorXd> alpha(F.f.alpha.data(), C);
  const Eigen::VectorXd plain = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(ops.lay.size)) -
                                ops.from_centres * (1.0 - alpha.array()).matrix();
  const VansSolver::State st = s.state();
  ASSERT_EQ(st.alpha_faces.size(), static_cast<std::size_t>(plain.size()));
  for (Eigen::Index f = 0; f < plain.size(); ++f)
    ASSERT_EQ(st.alpha_faces[static_cast<std::size_t>(f)], plain[f]) << "face " << f;
  FluidField views;
  views.grid = F.g;
  views.allocate();
  s.write_views(views, {0, 0, -9.81});
  const Eigen::Map<const Eigen::VectorXd> u(st.u.data(), plain.size()),
      ue(st.u_exchange.data(), plain.size());
  for (int a = 0; a < 3; ++a) {
    const Eigen::VectorXd uc = ops.to_centres[a] * u, uec = ops.to_centres[a] * ue;
    for (Eigen::Index c = 0; c < C; ++c) {
      const auto i = static_cast<std::size_t>(c);
      ASSERT_EQ(views.u[i][a], uc[c]) << "cell " << c << " component " << a;
      ASSERT_EQ(views.u_exchange[i][a], uec[c]) << "cell " << c << " component " << a;
    }
  }
}

}  // namespace
}  // namespace bedshear
