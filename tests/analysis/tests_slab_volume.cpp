// Exact slab volumes of a sphere against the spherical-cap formula, integrated independently.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/SlabVolume.hpp"
#include "analysis/ZBins.hpp"

using namespace bedshear::analysis;

namespace {

// The slab's volume as the integral of the cross-section pi (r^2 - (z - zc)^2), midpoint rule
// with 200 000 steps (error ~ r^3 / steps^2, far below the tolerance).
double integrated(double zc, double r, double z0, double z1) {
  const double lo = std::max(z0, zc - r), hi = std::min(z1, zc + r);
  if (hi <= lo) return 0;
  const int n = 200000;
  const double h = (hi - lo) / n;
  double v = 0;
  for (int i = 0; i < n; ++i) {
    const double z = lo + (i + 0.5) * h - zc;
    v += std::numbers::pi * (r * r - z * z) * h;
  }
  return v;
}

}  // namespace

TEST(SlabVolume, CapsOfAHemisphereAndAWholeSphere) {
  const double r = 1.5e-3, sphere = 4 * std::numbers::pi * r * r * r / 3;
  EXPECT_DOUBLE_EQ(sphere_cap_volume(r, r), sphere / 2);
  EXPECT_DOUBLE_EQ(sphere_cap_volume(r, 2 * r), sphere);
  EXPECT_EQ(sphere_cap_volume(r, -1e-3), 0.0);
  EXPECT_DOUBLE_EQ(sphere_cap_volume(r, 5 * r), sphere);
}

TEST(SlabVolume, SlabsMatchTheIntegratedCrossSection) {
  const double r = 1e-3, zc = 2.3e-3;
  for (const auto& [z0, z1] :
       {std::pair{1.0e-3, 1.7e-3}, std::pair{1.7e-3, 2.45e-3}, std::pair{2.45e-3, 3.2e-3},
        std::pair{3.2e-3, 4.0e-3}, std::pair{0.0, 1.4e-3}})
    EXPECT_NEAR(sphere_slab_volume(zc, r, z0, z1), integrated(zc, r, z0, z1), 1e-9 * r * r * r)
        << z0 << " " << z1;
}

TEST(SlabVolume, BinsShareASphereWithoutLoss) {
  const ZBins bins = ZBins::covering(0, 0.01, 0.37e-3);
  const double r = 1.1e-3, zc = 4.321e-3;
  double sum = 0;
  int touched = 0;
  bins.for_each_slab(zc, r, [&](int, double v) {
    sum += v;
    ++touched;
  });
  EXPECT_NEAR(sum, 4 * std::numbers::pi * r * r * r / 3, 1e-15 * r * r * r * 1e6);
  EXPECT_EQ(touched, 7);  // 2.2 mm over bins of 0.37 mm, not aligned: 7 bins
}
