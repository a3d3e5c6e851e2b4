// Hard cases of the liquid: they must run and stay finite, bounded and conserving.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/VansSolver.hpp"

namespace bedshear {
namespace {

// The paper's CFD step on cells four times smaller than the paper's in every direction
// (a periodic slice 4 paper cells long: 16 x 64 x 60), lid at the re-suspension speed.
TEST(FluidHardCases, PaperStepOnFourTimesFinerMesh) {
  const double dx = 0.1 / 42;
  const Grid g = Grid::box({0, 0, 0}, {4 * dx, 0.04, 0.03}, 16, 64, 60);
  const double U = 0.534, dt = 1e-4;
  VansSolver s(g, {931, 0.651}, [U](double) { return U; });
  // Explicit diffusion would be unstable here: nu dt (2/dx^2 + 2/dy^2 + 2/dz^2) > 1.
  const double nu = 0.651 / 931, h = dx / 4;
  ASSERT_GT(nu * dt * 6 / (h * h), 1.0);
  for (int n = 0; n < 6; ++n) {
    s.advance(n * dt, dt);
    ASSERT_TRUE(s.velocity().allFinite());
    EXPECT_LE(s.velocity().cwiseAbs().maxCoeff(), U * (1 + 1e-9));  // maximum principle
    EXPECT_LT(s.max_mass_residual(), 1e-9);
  }
  EXPECT_GT(s.velocity().maxCoeff(), 0.1 * U);  // the top layer has started to move
}

// A frozen, very drag-stiff bed: beta dt/(rho alpha) = 200 below 12 mm. The liquid must stay
// bounded and conserving, and deep in the bed it must move with the grains (Brinkman length
// sqrt(nu rho alpha / beta) = 0.02 mm). With alpha varying along x the grains are at rest (a
// moving grain velocity through a frozen, x-varying alpha would contradict continuity); with
// alpha uniform along x they creep at u_p.
void stiff_bed(bool alpha_varies_in_x, double up) {
  const Grid g = Grid::box({0, 0, 0}, {0.1, 0.04, 0.03}, 42, 16, 15);
  FluidField f;
  f.grid = g;
  f.allocate();
  const double rho = 931, dt = 1e-4, U = 0.106, stiff = 200;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t c = g.index(i, j, k);
        const Vec3 x = g.centre(i, j, k);
        if (x.z > 0.012) continue;
        f.alpha[c] = f.alpha_prev[c] =
            0.4 + (alpha_varies_in_x ? 0.05 * std::sin(2 * M_PI * x.x / 0.1) : 0.0);
        f.beta[c] = stiff * rho * f.alpha[c] / dt;
        f.beta_up[c] = {f.beta[c] * up, 0, 0};
      }
  VansSolver s(g, {rho, 0.651}, [U](double) { return U; });
  for (int n = 0; n < 20; ++n) {
    s.advance(n * dt, dt, &f);
    ASSERT_TRUE(s.velocity().allFinite());
    EXPECT_LE(s.velocity().cwiseAbs().maxCoeff(), U * (1 + 1e-9));
    EXPECT_LT(s.max_mass_residual(), 1e-9);
  }
  // Away from walls u = u_p to round-off; a cell touching the side and bottom walls is held back
  // by the wall fluxes against the drag: |u - u_p| <= u_p nu (2/dy^2 + 2/dz^2) / (beta/(rho
  // alpha)).
  const double nu = 0.651 / rho, d = stiff / dt;
  const double tol = up * nu * (2 / (g.dy() * g.dy()) + 2 / (g.dz(0) * g.dz(0))) / d + 1e-9 * U;
  const Eigen::VectorXd ux = s.centre_velocity(0);
  for (int k = 0; k < g.nz; ++k) {
    if (g.zc(k) > 0.006) continue;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        EXPECT_NEAR(ux[static_cast<Eigen::Index>(g.index(i, j, k))], up, tol);
  }
}

TEST(FluidHardCases, FrozenVeryStiffDragBedAtRest) {
  stiff_bed(true, 0.0);
}
TEST(FluidHardCases, FrozenVeryStiffDragCreepingBed) {
  stiff_bed(false, 0.01);
}

}  // namespace
}  // namespace bedshear
