// Grain generation: seeded determinism, truncated-Gaussian diameters (moments against the
// analytic truncated normal), counts from a solid volume, no overlap (brute force, periodic
// images included), placement inside the region, errors for regions that cannot hold the grains.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/Error.hpp"
#include "grains/Generation.hpp"

namespace bedshear {
namespace {

const Vec3 box_lo{0, 0, 0}, box_hi{0.03, 0.015, 0.04};
const bool periodic_x[3] = {true, false, false};

GrainBatch small_batch(long long count, std::uint64_t seed = 7) {
  GrainBatch b;
  b.species = "small";
  b.count = count;
  b.diameter_mean = 2e-3;
  b.diameter_std = 1e-4;
  b.diameter_cut = 2e-4;
  b.region_lo = {0, 0, 0.01};
  b.region_hi = {0.03, 0.015, 0.04};
  b.seed = seed;
  return b;
}

double min_gap(const GrainSet& g, double Lx) {
  double gap = 1e9;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j) {
      Vec3 d = g.position[i] - g.position[j];
      d.x -= Lx * std::nearbyint(d.x / Lx);
      gap = std::min(gap, norm(d) - g.radius[i] - g.radius[j]);
    }
  return gap;
}

TEST(Generation, SameSeedSameBitsOtherSeedOtherGrains) {
  GrainSet a, b, c;
  generate_batch(small_batch(300), 0, box_lo, box_hi, periodic_x, "g", a);
  generate_batch(small_batch(300), 0, box_lo, box_hi, periodic_x, "g", b);
  generate_batch(small_batch(300, 8), 0, box_lo, box_hi, periodic_x, "g", c);
  ASSERT_EQ(a.size(), 300u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.position[i], b.position[i]);
    EXPECT_EQ(a.radius[i], b.radius[i]);
  }
  EXPECT_NE(a.position[0], c.position[0]);
}

TEST(Generation, TruncatedGaussianMoments) {
  GrainSet g;
  GrainBatch b = small_batch(2000);
  b.region_hi.z = 0.2;  // roomy: this test is about diameters
  const Vec3 hi{0.03, 0.015, 0.2};
  generate_batch(b, 0, box_lo, hi, periodic_x, "g", g);
  double mean = 0, var = 0;
  for (double r : g.radius) {
    EXPECT_GE(2 * r, 1.8e-3 - 1e-15);
    EXPECT_LE(2 * r, 2.2e-3 + 1e-15);
    mean += 2 * r / 2000.0;
  }
  for (double r : g.radius) var += (2 * r - mean) * (2 * r - mean) / 1999.0;
  // Normal truncated at +-2 sigma: variance sigma^2 (1 - 2 * 2 phi(2) / (2 Phi(2) - 1)).
  const double phi2 = std::exp(-2.0) / std::sqrt(2 * std::numbers::pi);
  const double Phi2m = std::erf(2 / std::sqrt(2.0));  // 2 Phi(2) - 1
  const double sd = 1e-4 * std::sqrt(1 - 4 * phi2 / Phi2m);
  EXPECT_NEAR(mean, 2e-3, 4 * sd / std::sqrt(2000.0));
  EXPECT_NEAR(std::sqrt(var), sd, 0.05 * sd);  // about 3 standard errors of the sample sd
}

TEST(Generation, CountFromSolidVolume) {
  // Constant diameter: count = V / (pi/6 d^3) exactly.
  GrainBatch b = small_batch(0);
  b.diameter_std = 0;
  b.solid_volume = 100.4 * std::numbers::pi / 6 * 8e-9;
  GrainSet g;
  generate_batch(b, 0, box_lo, box_hi, periodic_x, "g", g);
  EXPECT_EQ(g.size(), 100u);
  // Gaussian: E[d^3] = mu^3 + 3 mu sigma_t^2 (odd moments vanish).
  const double phi2 = std::exp(-2.0) / std::sqrt(2 * std::numbers::pi);
  const double st2 = 1e-8 * (1 - 4 * phi2 / std::erf(std::sqrt(2.0)));
  const double ed3 = 8e-9 + 3 * 2e-3 * st2;
  GrainBatch c = small_batch(0);
  c.solid_volume = 400 * std::numbers::pi / 6 * ed3;
  GrainSet h;
  generate_batch(c, 0, box_lo, box_hi, periodic_x, "g", h);
  EXPECT_EQ(h.size(), 400u);
}

TEST(Generation, NoOverlapInsideRegionIdsContinue) {
  GrainSet g;
  GrainBatch large = small_batch(100, 3);
  large.diameter_mean = 3e-3;
  large.region_lo = {0, 0, 0};
  large.region_hi = {0.03, 0.015, 0.015};
  generate_batch(large, 0, box_lo, box_hi, periodic_x, "large", g);
  const std::size_t n_large = g.size();
  generate_batch(small_batch(500, 4), 1, box_lo, box_hi, periodic_x, "small", g);
  EXPECT_GT(min_gap(g, 0.03), 0.0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_EQ(g.id[i], static_cast<std::int64_t>(i));
    const double r = g.radius[i];
    const double zlo = i < n_large ? 0.0 : 0.01, zhi = i < n_large ? 0.015 : 0.04;
    EXPECT_GE(g.position[i].z - r, zlo - 1e-15);
    EXPECT_LE(g.position[i].z + r, zhi + 1e-15);
    EXPECT_GE(g.position[i].y - r, -1e-15);
    EXPECT_LE(g.position[i].y + r, 0.015 + 1e-15);
    EXPECT_GE(g.position[i].x, 0.0);  // periodic: centres wrap, spheres may straddle x = 0
    EXPECT_LT(g.position[i].x, 0.03);
    EXPECT_EQ(g.species[i], i < n_large ? 0 : 1);
  }
}

TEST(Generation, RegionThatCannotHoldTheGrainsIsAnInputError) {
  GrainSet g;
  GrainBatch b = small_batch(5000);
  EXPECT_THROW(generate_batch(b, 0, box_lo, box_hi, periodic_x, "grains[0]", g), InputError);
  GrainBatch thin = small_batch(1);
  thin.region_hi.y = 1e-3;  // narrower than a grain
  EXPECT_THROW(generate_batch(thin, 0, box_lo, box_hi, periodic_x, "grains[1]", g), InputError);
}

TEST(Generation, ExplicitGrains) {
  GrainSet g;
  GrainBatch b;
  b.positions = {{0.01, 0.005, 0.005}, {0.02, 0.005, 0.005}};
  b.diameters = {2e-3};
  b.velocities = {{0, 0, -1}, {0, 0, 1}};
  generate_batch(b, 2, box_lo, box_hi, periodic_x, "g", g);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_DOUBLE_EQ(g.radius[1], 1e-3);
  EXPECT_EQ(g.velocity[1].z, 1.0);
  EXPECT_EQ(g.species[0], 2);
}

}  // namespace
}  // namespace bedshear
