// z_s, z_c and z_f on profiles whose answer is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/BedLevels.hpp"

using namespace bedshear::analysis;

namespace {

const ZBins kBins{0, 0.5e-3, 60};  // 30 mm in bins of 0.5 mm

template <class F>
std::vector<double> sample(F&& f) {
  std::vector<double> v;
  for (int k = 0; k < kBins.count; ++k) v.push_back(f(kBins.centre(k)));
  return v;
}

}  // namespace

TEST(BedLevels, SaturatedFractionIgnoresTheFloorsLayering) {
  // phi oscillates by +-0.1 with the grain period d = 4 bins about 0.6, up to 20 mm: a running
  // mean over one period is 0.6 wherever it lies inside the bed.
  const double d = 4 * kBins.width;
  const auto phi = sample([&](double z) {
    return z < 20e-3 ? 0.6 + 0.1 * std::sin(2 * std::numbers::pi * z / d + 0.3) : 0.0;
  });
  EXPECT_NEAR(saturated_fraction(phi, 4), 0.6, 1e-12);
}

TEST(BedLevels, SurfaceIsWherePhiFallsToHalfItsSaturatedValue) {
  // A linear fall from 0.6 at 15 mm to 0 at 19 mm: half at 17 mm, between bin centres.
  const auto phi = sample([](double z) { return std::clamp(0.6 * (19e-3 - z) / 4e-3, 0.0, 0.6); });
  EXPECT_NEAR(surface_height(kBins, phi, 0.6), 17e-3, 1e-15);
  // With a layering peak low down the scan from the top still finds the surface.
  auto layered = phi;
  layered[2] = 0.2;
  EXPECT_NEAR(surface_height(kBins, layered, 0.6), 17e-3, 1e-15);
  EXPECT_TRUE(std::isnan(surface_height(kBins, std::vector<double>(60, 0.0), 0.6)));
}

TEST(BedLevels, KinkIsWhereTwoExponentialsMeet) {
  // ln V_x is a broken line: slope 1500 /m below z_c = 11.1 mm, 400 /m above.
  const double zc = 11.1e-3;
  const auto vx =
      sample([&](double z) { return 1e-3 * std::exp(z < zc ? 1500 * (z - zc) : 400 * (z - zc)); });
  const Kink k = kink_height(kBins, vx, 1e-3, 16e-3, 3);
  EXPECT_NEAR(k.z, zc, 1e-12);
  EXPECT_NEAR(k.slope_below, 1500, 1e-6);
  EXPECT_NEAR(k.slope_above, 400, 1e-6);
  // Fewer bins than two fits of 3 need: no kink.
  EXPECT_TRUE(std::isnan(kink_height(kBins, vx, 1e-3, 3e-3, 3).z));
}

TEST(BedLevels, ForceDepartureIsWhereTheThresholdIsCrossed) {
  // F = F0 up to 12 mm, then rising by 100 % per 4 mm: a 20 % departure at 12.8 mm.
  const double f0 = 4.5e-5;
  const auto f = sample([&](double z) { return z < 12e-3 ? f0 : f0 * (1 + (z - 12e-3) / 4e-3); });
  EXPECT_NEAR(departure_height(kBins, f, 2e-3, 10e-3, 0.2), 12.8e-3, 1e-15);
  // The reference is the creep layer's mean; a threshold never met gives NaN.
  EXPECT_TRUE(std::isnan(departure_height(kBins, f, 2e-3, 10e-3, 100.0)));
}

TEST(BedLevels, ForceDepartureStaysAboveTheCreepRange) {
  // The creep range's top bin (9.75 mm) already 30 % off its mean and the next one 30.1 % off:
  // the departure is at that top bin, not extrapolated below it (a division by 0.1 % once gave
  // z_f tens of grain diameters below the floor).
  const double f0 = 1.0;
  auto f = sample([&](double z) { return z < 9.5e-3 ? f0 : f0 * 1.6; });
  const double zc_top = kBins.centre(19);  // the last centre inside [2, 10] mm
  ASSERT_NEAR(zc_top, 9.75e-3, 1e-15);
  double sum = 0;
  int n = 0;
  for (int k = 4; k <= 19; ++k) sum += f[static_cast<std::size_t>(k)], ++n;
  const double ref = sum / n;
  f[20] = ref + 1.001 * std::abs(f[19] - ref);
  const double z = departure_height(kBins, f, 2e-3, 10e-3, 0.2);
  EXPECT_GE(z, zc_top);
  EXPECT_NEAR(z, zc_top, 1e-15);
}
