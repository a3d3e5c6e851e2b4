// Void-fraction kernels: exact solid-volume conservation (also across periodic sides and at
// walls), bounded alpha when cells are smaller than grains, and the Gaussian kernel's
// mesh independence against its continuum value.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/Error.hpp"
#include "coupling/BoundVoidFraction.hpp"
#include "coupling/VoidFractionCentre.hpp"
#include "coupling/VoidFractionDivided.hpp"
#include "coupling/VoidFractionKernelGaussian.hpp"
#include "tests/coupling/TestGrains.hpp"

namespace bedshear {
namespace {

std::vector<double> volumes(const Grid& grid) {
  std::vector<double> v(grid.cells());
  for (int k = 0; k < grid.nz; ++k)
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) v[grid.index(i, j, k)] = grid.volume(k);
  return v;
}

void expect_conserving(const Grid& grid, const GrainSet& g, const GrainWeights& w) {
  ASSERT_EQ(w.grains(), g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    double s = 0;
    for (std::size_t e = w.start[i]; e < w.start[i + 1]; ++e) {
      EXPECT_GE(w.weight[e], 0.0);
      EXPECT_LT(w.cell[e], grid.cells());
      s += w.weight[e];
    }
    EXPECT_NEAR(s, 1.0, 1e-14) << "grain " << i;
  }
  const auto solid = solid_volume(g, w, grid.cells());
  double sum = 0;
  for (double s : solid) sum += s;
  EXPECT_NEAR(sum / test::total_volume(g), 1.0, 1e-13);
}

TEST(VoidFractionDivided, TwentyNineSatellitesOfEqualShare) {
  const auto& o = VoidFractionDivided::unit_offsets();
  ASSERT_EQ(o.size(), 29u);
  Vec3 sum;
  for (const Vec3& x : o) {
    EXPECT_LT(norm(x), 1.0);
    sum += x;
  }
  EXPECT_NEAR(norm(sum), 0.0, 1e-14);  // symmetric: the centroid stays at the centre
}

class KernelConservation : public ::testing::TestWithParam<std::string> {};

std::unique_ptr<VoidFractionKernel> kernel(const std::string& name) {
  if (name == "divided") return std::make_unique<VoidFractionDivided>();
  if (name == "gaussian") return std::make_unique<VoidFractionKernelGaussian>(0.5);
  return std::make_unique<VoidFractionCentre>();
}

TEST_P(KernelConservation, PeriodicSidesAndWalls) {
  // 3 mm grains in a 12 x 9 x 15 mm box with cells of about 1.5 mm, grains everywhere
  // (across the periodic x side and through the walls in y and z), stretched z.
  const Grid grid = Grid::box({0, 0, 0}, {0.012, 0.009, 0.015}, 8, 6, 10, 2.0);
  const GrainSet g = test::random_grains(grid, 60, 0.003);
  GrainWeights w;
  kernel(GetParam())->weights(grid, g, w);
  expect_conserving(grid, g, w);
}

TEST_P(KernelConservation, PeriodicInBothSidesWithOneCellAcross) {
  Grid grid = Grid::box({0, 0, 0}, {0.004, 0.004, 0.02}, 1, 2, 12, 1.0, true);
  const GrainSet g = test::random_grains(grid, 20, 0.003, 11);
  GrainWeights w;
  kernel(GetParam())->weights(grid, g, w);
  expect_conserving(grid, g, w);
}

TEST_P(KernelConservation, DenseBedInCellsHalfAGrainWideStaysBounded) {
  // Packing 0.64 of 3 mm grains, cells 1.5 mm: unbounded kernels put more than a cell's volume
  // of solid into some cells.
  const Grid grid = Grid::box({0, 0, 0}, {0.015, 0.015, 0.015}, 10, 10, 10);
  const GrainSet g = test::lattice_grains(grid, 0.003, 0.64, 0.0, 0.0105);
  GrainWeights w;
  kernel(GetParam())->weights(grid, g, w);
  const auto vol = volumes(grid);
  const double alpha_min = 0.3;
  GrainWeights scratch;
  std::vector<double> handed;
  const BoundReport r = bound_void_fraction(grid, g, vol, alpha_min, w, scratch, handed);
  expect_conserving(grid, g, w);
  const auto solid = solid_volume(g, w, grid.cells());
  // The solid the bound hands on (the void fraction's, without a pass of its own) is that of the
  // weights it returns, bit for bit, whether it moved volume or not.
  ASSERT_EQ(handed.size(), solid.size());
  for (std::size_t c = 0; c < solid.size(); ++c) ASSERT_EQ(handed[c], solid[c]) << "cell " << c;
  for (std::size_t c = 0; c < solid.size(); ++c) {
    const double alpha = 1 - solid[c] / vol[c];
    EXPECT_GE(alpha, alpha_min - 1e-12) << "cell " << c;
    EXPECT_LE(alpha, 1.0 + 1e-15);
  }
  if (GetParam() != "gaussian") {
    EXPECT_GT(r.moved, 0.0);  // the bound had work to do
  }
}

INSTANTIATE_TEST_SUITE_P(Kernels, KernelConservation,
                         ::testing::Values("divided", "gaussian", "centre"));

TEST(VoidFractionBound, MovesTheExcessToTheNearestRoomInOnePass) {
  // Every bottom cell holds three cells' worth of the bound (centre kernel, 2 x 2 x 8 cells of
  // 1 mm, walls in y): each bottom cell's only room at distance 1 is the cell above it, at
  // distance 2 the one above that, so the bed ends exactly at the bound in the three lowest
  // layers and empty above, each grain's weights spread over its own column only.
  const Grid grid = Grid::box({0, 0, 0}, {0.002, 0.002, 0.008}, 2, 2, 8);
  const double alpha_min = 0.3, cap = (1 - alpha_min) * 1e-9;
  const double d = std::cbrt(6 * (3 * cap / 4) / std::numbers::pi);  // four grains per cell
  GrainSet g;
  for (int c = 0; c < 4; ++c)
    for (int q = 0; q < 4; ++q)
      g.add(4 * c + q, {0.0005 + 0.001 * (c % 2), 0.0005 + 0.001 * (c / 2), 0.0005}, d, 2500, 0);
  GrainWeights w;
  VoidFractionCentre().weights(grid, g, w);
  const BoundReport r = bound_void_fraction(grid, g, volumes(grid), alpha_min, w);
  expect_conserving(grid, g, w);
  const auto solid = solid_volume(g, w, grid.cells());
  for (int k = 0; k < grid.nz; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        EXPECT_NEAR(solid[grid.index(i, j, k)], k < 3 ? cap : 0.0, 1e-12 * cap)
            << "cell " << i << " " << j << " " << k;
  EXPECT_NEAR(r.moved, 4 * 2 * cap, 1e-12 * cap);
  EXPECT_EQ(r.entries, 3 * r.entries_in);  // each weight now in its cell and the two above
}

TEST(VoidFractionBound, RefusesMoreSolidThanTheGridCanHold) {
  const Grid grid = Grid::box({0, 0, 0}, {0.003, 0.003, 0.003}, 2, 2, 2);
  GrainSet g;
  for (int i = 0; i < 8; ++i) g.add(i, {0.0015, 0.0015, 0.0015}, 0.003, 2500, 0);
  GrainWeights w;
  VoidFractionCentre().weights(grid, g, w);
  EXPECT_THROW(bound_void_fraction(grid, g, volumes(grid), 0.3, w), NumericalError);
}

TEST(VoidFractionKernelGaussian, CellValueConvergesToTheContinuumKernel) {
  // One grain at the centre of a cube of cells of size h: the solid fraction of the centre cell
  // tends, as h -> 0 and independently of the mesh, to V_p g(0), g the kernel cut at 3 s and
  // renormalised: g(0) = (2 pi s^2)^(-3/2) / erf(3/sqrt2)^3. The cell average of a Gaussian
  // differs from its peak by 3 h^2 / (24 s^2) to leading order: second order in h.
  const double d = 0.003, s = 0.5 * d;
  const double vp = std::numbers::pi / 6 * d * d * d;
  const double exact = vp / std::pow(2 * std::numbers::pi * s * s, 1.5) /
                       std::pow(std::erf(3 / std::numbers::sqrt2), 3);
  std::vector<double> h, err;
  for (int n : {11, 23, 47}) {
    const double L = 0.024;
    const Grid grid = Grid::box({0, 0, 0}, {L, L, L}, n, n, n);
    GrainSet g;
    g.add(0, {L / 2, L / 2, L / 2}, d, 2500, 0);
    GrainWeights w;
    VoidFractionKernelGaussian(0.5).weights(grid, g, w);
    const auto solid = solid_volume(g, w, grid.cells());
    h.push_back(L / n);
    const double phi = solid[grid.index(n / 2, n / 2, n / 2)] / std::pow(h.back(), 3);
    err.push_back(1 - phi / exact);
  }
  const double order = std::log(err[1] / err[2]) / std::log(h[1] / h[2]);
  EXPECT_NEAR(order, 2.0, 0.05);
  EXPECT_NEAR(err[2], 3 * h[2] * h[2] / (24 * s * s), 0.05 * err[2]);
}

TEST(VoidFractionKernelGaussian, MirrorsAtAWall) {
  // A grain touching the floor: the 1-D weights in z hold the mirrored part inside.
  std::vector<double> faces{0, 0.001, 0.002, 0.003, 0.004, 0.005, 0.006};
  std::vector<int> cells;
  std::vector<double> w;
  VoidFractionKernelGaussian::weights_1d(faces, false, 0.0015, 0.0015, 0.0045, cells, w);
  double sum = 0;
  for (double x : w) sum += x;
  EXPECT_NEAR(sum, 1.0, 1e-15);
  // Mirror image at -1.5 mm: the first cell gets the original's [0,1] mm plus the image's.
  const double q = 1 / (std::numbers::sqrt2 * 0.0015);
  const double own = 0.5 * (std::erf(-0.0005 * q) - std::erf(-0.0015 * q));
  const double image = 0.5 * (std::erf(0.0025 * q) - std::erf(0.0015 * q));
  const double direct_total = 0.5 * (std::erf(0.0045 * q) - std::erf(-0.0015 * q));
  const double image_total = 0.5 * (std::erf(0.0045 * q) - std::erf(0.0015 * q));
  EXPECT_NEAR(w[0], (own + image) / (direct_total + image_total), 1e-14);
}

// The 1-D weights sum and reset only the cells the images touch (speed work): they must have the
// bits of the plain sum over every cell, at walls, across periodic sides and far outside. The plain
// sum takes erf at an unclipped end of the cut as the constant erf(cut / (sqrt2 s)) too (`edge`);
// with erf evaluated there instead, the weights agree to round-off.
TEST(VoidFractionKernelGaussian, TouchedCellsGiveThePlainSumsBits) {
  for (const bool graded : {false, true}) {
    // Uniform faces as along x and y, and faces graded towards the floor as along z.
    std::vector<double> faces(43);
    for (int k = 0; k <= 42; ++k) {
      const double u = static_cast<double>(k) / 42;
      faces[k] = 0.09 * (graded ? u * u : u);
    }
    auto plain = [&](bool periodic, double x0, double s, double cut, bool edge_constant,
                     std::vector<int>& cells, std::vector<double>& w) {
      const double edge = std::erf(cut / (std::numbers::sqrt2 * s));
      const int n = 42;
      const double L = faces.back() - faces.front(), q = 1.0 / (std::numbers::sqrt2 * s);
      std::vector<double> acc(n, 0.0), centres;
      if (periodic)
        for (long long m = static_cast<long long>(std::floor((faces.front() - x0 - cut) / L));
             m <= static_cast<long long>(std::ceil((faces.back() - x0 + cut) / L)); ++m)
          centres.push_back(x0 + static_cast<double>(m) * L);
      else
        centres = {x0, 2 * faces.front() - x0, 2 * faces.back() - x0};
      for (double xc : centres) {
        const double lo = std::max(faces.front(), xc - cut), hi = std::min(faces.back(), xc + cut);
        for (int k = 0; k < n && hi > lo; ++k) {
          const double a = std::max(lo, faces[k]), b = std::min(hi, faces[k + 1]);
          const bool a_cut = edge_constant && a == lo && lo == xc - cut;
          const bool b_cut = edge_constant && b == hi && hi == xc + cut;
          const double ea = a_cut ? -edge : std::erf((a - xc) * q);
          const double eb = b_cut ? edge : std::erf((b - xc) * q);
          if (b > a) acc[k] += 0.5 * (eb - ea);
        }
      }
      double total = 0;
      for (double v : acc) total += v;
      cells.clear();
      w.clear();
      for (int k = 0; k < n; ++k)
        if (acc[k] > 0) {
          cells.push_back(k);
          w.push_back(acc[k] / total);
        }
    };
    std::vector<double> acc(42, 0.0);
    std::vector<double> centres{0.0, 0.0004, 0.0137, 0.045, 0.0893, 0.09, 0.0911};
    for (int m = 0; m <= 40; ++m) centres.push_back(-0.005 + 0.1 * m / 40);  // every cell
    for (const bool periodic : {true, false})
      for (const double x0 : centres)
        for (const double s : {0.001, 0.0015, 0.03}) {
          std::vector<int> c1, c2, c3;
          std::vector<double> w1, w2, w3;
          const double edge = std::erf(3 * s / (std::numbers::sqrt2 * s));
          VoidFractionKernelGaussian::weights_1d(faces, periodic, x0, s, 3 * s, edge, acc, c1, w1);
          plain(periodic, x0, s, 3 * s, true, c2, w2);
          plain(periodic, x0, s, 3 * s, false, c3, w3);
          ASSERT_EQ(c1, c2) << graded << periodic << " " << x0 << " " << s;
          ASSERT_EQ(c1, c3) << graded << periodic << " " << x0 << " " << s;
          for (std::size_t e = 0; e < w1.size(); ++e) {
            ASSERT_EQ(w1[e], w2[e]) << periodic << " " << x0 << " " << s << " entry " << e;
            // Weights of at most 1: a few units of round-off.
            EXPECT_NEAR(w1[e], w3[e], 2e-15) << periodic << " " << x0 << " " << s << " entry " << e;
          }
          for (double a : acc) ASSERT_EQ(a, 0.0);
        }
  }
}

// The Gaussian kernel writes its tensor product in place (speed work): it must list the cells and
// weights GrainWeights::append gives for the product of the 1-D weights, bit for bit; the volumes'
// division and the two-field sample are checked against their plain forms on the same weights.
TEST(VoidFractionKernelGaussian, InPlaceTensorProductGivesTheAppendsBits) {
  const Grid grid = Grid::box({0, 0, 0}, {0.012, 0.009, 0.015}, 8, 6, 10, 2.0);
  const GrainSet g = test::random_grains(grid, 60, 0.003);
  const double width = 0.5, cutoff = 3.0;
  GrainWeights fast, plain;
  VoidFractionKernelGaussian(width, cutoff).weights(grid, g, fast);
  auto faces = [](double lo, double hi, int n) {
    std::vector<double> f(static_cast<std::size_t>(n) + 1);
    for (int k = 0; k <= n; ++k) f[k] = lo + (hi - lo) * k / n;
    f[n] = hi;
    return f;
  };
  const auto fx = faces(grid.lo.x, grid.hi.x, grid.nx), fy = faces(grid.lo.y, grid.hi.y, grid.ny);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double s = width * 2 * g.radius[i];
    std::vector<int> cx, cy, cz;
    std::vector<double> wx, wy, wz;
    const double edge = VoidFractionKernelGaussian::edge_erf(cutoff);
    std::vector<double> ax(fx.size() - 1, 0.0), ay(fy.size() - 1, 0.0), az(grid.nz, 0.0);
    VoidFractionKernelGaussian::weights_1d(fx, grid.periodic_x, g.position[i].x, s, cutoff * s,
                                           edge, ax, cx, wx);
    VoidFractionKernelGaussian::weights_1d(fy, grid.periodic_y, g.position[i].y, s, cutoff * s,
                                           edge, ay, cy, wy);
    VoidFractionKernelGaussian::weights_1d(grid.zf, false, g.position[i].z, s, cutoff * s, edge, az,
                                           cz, wz);
    std::vector<std::size_t> cells;
    std::vector<double> w;
    for (std::size_t c = 0; c < cz.size(); ++c)
      for (std::size_t b = 0; b < cy.size(); ++b)
        for (std::size_t a = 0; a < cx.size(); ++a) {
          cells.push_back(grid.index(cx[a], cy[b], cz[c]));
          w.push_back(wx[a] * wy[b] * wz[c]);
        }
    plain.append(cells, w);
  }
  ASSERT_EQ(fast.start, plain.start);
  ASSERT_EQ(fast.cell, plain.cell);
  for (std::size_t e = 0; e < plain.weight.size(); ++e) ASSERT_EQ(fast.weight[e], plain.weight[e]);

  const auto vol = volumes(grid);
  std::vector<double> inverse(vol.size());
  for (std::size_t c = 0; c < vol.size(); ++c) inverse[c] = 1.0 / vol[c];
  fast.set_inverse_volumes(inverse);
  for (std::size_t e = 0; e < fast.weight.size(); ++e) {
    ASSERT_EQ(fast.weight_over_volume(e), fast.weight[e] * inverse[fast.cell[e]]);
    // The product with 1 / V against the quotient: three roundings of at most u = 2^-53 apart.
    const double q = fast.weight[e] / vol[fast.cell[e]];
    EXPECT_NEAR(fast.weight_over_volume(e), q, 3 * 0x1p-53 * q) << "entry " << e;
  }

  std::vector<double> alpha(grid.cells());
  std::vector<Vec3> u(grid.cells());
  for (std::size_t c = 0; c < grid.cells(); ++c) {
    alpha[c] = 0.4 + 0.5 * std::sin(0.7 * static_cast<double>(c));
    u[c] = {std::cos(0.3 * static_cast<double>(c)), 0.1 * static_cast<double>(c % 7), -0.2};
  }
  for (std::size_t i = 0; i < g.size(); ++i) {
    double a = 0;
    Vec3 v;
    fast.sample(i, alpha, a, u, v);
    ASSERT_EQ(a, fast.sample(i, alpha)) << "grain " << i;
    const Vec3 v1 = fast.sample(i, u);
    ASSERT_TRUE(v.x == v1.x && v.y == v1.y && v.z == v1.z) << "grain " << i;
  }
}

}  // namespace
}  // namespace bedshear
