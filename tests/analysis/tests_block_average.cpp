// Blocking error bars against the known variance of the mean of correlated series.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/BlockAverage.hpp"

using namespace bedshear::analysis;

namespace {

// AR(1): x_t = c x_{t-1} + e_t, unit innovations. Var(x) = 1/(1-c^2); the variance of the mean
// of n samples is Var(x)/n (1+c)/(1-c) for n >> the correlation time (Priestley 1981).
std::vector<double> ar1(double c, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> e(0, 1);
  std::vector<double> x(n);
  double v = e(rng) / std::sqrt(1 - c * c);
  for (auto& xi : x) xi = v = c * v + e(rng);
  return x;
}

}  // namespace

TEST(BlockAverage, UncorrelatedSamplesGiveSigmaOverRootN) {
  const auto x = ar1(0.0, 1 << 14, 3);
  const MeanError m = block_average(x, 16);
  // The estimate of an error from m blocks scatters by 1/sqrt(2 (m - 1)); with the maximum
  // over levels of at least 16 blocks it lies within +30 % / -10 % (5 sigma of the finest).
  const double expect = 1 / std::sqrt(static_cast<double>(x.size()));
  EXPECT_GT(m.error, 0.9 * expect);
  EXPECT_LT(m.error, 1.3 * expect);
  EXPECT_EQ(m.samples, 1 << 14);
}

TEST(BlockAverage, CorrelatedSamplesGetTheLargerErrorOfTheirCorrelationTime) {
  const double c = 0.9;
  const std::size_t n = 1 << 16;
  const auto x = ar1(c, n, 11);
  const double expect = std::sqrt(1 / (1 - c * c) / n * (1 + c) / (1 - c));
  const MeanError m = block_average(x, 16);
  EXPECT_GT(m.error, 0.8 * expect);  // naive sigma/sqrt(n) would be 0.23 of it
  EXPECT_LT(m.error, 1.3 * expect);
  EXPECT_GT(m.block_size, 8);  // the plateau starts past the correlation time of ~10 samples
}

TEST(BlockAverage, NanSamplesAreLeftOutAndAConstantHasNoError) {
  const std::vector<double> x{2, NAN, 2, 2, NAN, 2};
  const MeanError m = block_average(x);
  EXPECT_EQ(m.mean, 2);
  EXPECT_EQ(m.error, 0);
  EXPECT_EQ(m.samples, 4);
  EXPECT_TRUE(std::isnan(block_average({1.0}).error));
  const MeanError b = independent_mean({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(b.mean, 2.5);
  EXPECT_DOUBLE_EQ(b.error, std::sqrt(5.0 / 3 / 4));
}
