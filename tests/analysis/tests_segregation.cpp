// The degree of segregation on two species in known layers, and its exponential fit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "analysis/Segregation.hpp"
#include "tests/analysis/Lattice.hpp"

using namespace bedshear;
using namespace bedshear::analysis;

TEST(Segregation, LayersSwappedAreAPerfectSegregation) {
  analysis::testing::LatticeSpec spec;
  spec.layers = 4;
  spec.large_layers = 2;  // large below small: the initial state
  const Snapshot t0 = analysis::testing::lattice(spec);
  const double a = 2 * spec.radius;
  EXPECT_NEAR(species_height(t0, 0), a, 1e-15);      // layers at a/2 and 3a/2
  EXPECT_NEAR(species_height(t0, 1), 3 * a, 1e-15);  // layers at 5a/2 and 7a/2
  Snapshot swapped = t0, mixed = t0;
  for (auto& sp : swapped.grains.species) sp = 1 - sp;
  // Mixed: every other grain of each layer of one species, the other of the other.
  for (std::size_t i = 0; i < mixed.grains.species.size(); ++i)
    mixed.grains.species[i] = static_cast<int>(i % 2);
  const double sep0 = species_height(t0, 1) - species_height(t0, 0);
  EXPECT_DOUBLE_EQ(segregation_degree(sep0, sep0), 0.0);
  EXPECT_NEAR(segregation_degree(species_height(swapped, 1) - species_height(swapped, 0), sep0),
              1.0, 1e-15);
  EXPECT_NEAR(segregation_degree(species_height(mixed, 1) - species_height(mixed, 0), sep0), 0.5,
              1e-15);
}

TEST(Segregation, FitRecoversAnExactSaturatingExponential) {
  std::vector<double> t, a;
  for (int k = 0; k <= 40; ++k) {
    t.push_back(2.0 + 0.5 * k);
    a.push_back(0.35 * -std::expm1(-(t.back() - 2.0) / 3.7));
  }
  const ExponentialFit f = fit_saturating_exponential(t, a);
  ASSERT_TRUE(f.ok) << f.message;
  EXPECT_NEAR(f.amplitude, 0.35, 1e-9);
  EXPECT_NEAR(f.time_constant, 3.7, 1e-8);
  EXPECT_LT(f.rms, 1e-10);
}

TEST(Segregation, FitErrorsCoverTheScatterOfNoisyData) {
  // A deterministic +-0.01 alternation on the same curve: the fit stays within 3 of its
  // standard errors of the truth.
  std::vector<double> t, a;
  for (int k = 0; k <= 60; ++k) {
    t.push_back(0.25 * k);
    a.push_back(0.5 * -std::expm1(-t.back() / 2.0) + (k % 2 ? 0.01 : -0.01));
  }
  const ExponentialFit f = fit_saturating_exponential(t, a);
  ASSERT_TRUE(f.ok);
  EXPECT_LT(std::abs(f.amplitude - 0.5), 3 * f.amplitude_error + 1e-12);
  EXPECT_LT(std::abs(f.time_constant - 2.0), 3 * f.time_constant_error + 1e-12);
  EXPECT_GT(f.time_constant_error, 0);
  EXPECT_FALSE(fit_saturating_exponential({0, 1}, {0, 0.1}).ok);
}

TEST(Segregation, ALinearRiseIsRefusedAsAFitAndGivesItsSlope) {
  // alpha still rising linearly over the window (tau >> window): the least-squares optimum is
  // the scan's bound, not a time constant; the initial slope is what the data measure.
  std::vector<double> t, a;
  for (int k = 0; k <= 60; ++k) {
    t.push_back(0.2 + 0.05 * k);
    a.push_back(8.5e-5 * (t.back() - 0.2));
  }
  const ExponentialFit f = fit_saturating_exponential(t, a);
  EXPECT_FALSE(f.ok);
  EXPECT_NE(f.message.find("has not begun to saturate"), std::string::npos) << f.message;
  EXPECT_NEAR(f.initial_slope, 8.5e-5, 1e-18);
  // A saturating rise keeps its fit and gives its initial slope too (the chord's, for a
  // curve: below A / tau).
  std::vector<double> b;
  for (double x : t) b.push_back(0.35 * -std::expm1(-(x - 0.2) / 0.5));
  const ExponentialFit g = fit_saturating_exponential(t, b);
  ASSERT_TRUE(g.ok) << g.message;
  EXPECT_GT(g.initial_slope, 0);
  EXPECT_LT(g.initial_slope, 0.35 / 0.5);
  // A jump within the first interval is not a time constant either.
  std::vector<double> c(t.size(), 0.2);
  c[0] = 0;
  EXPECT_FALSE(fit_saturating_exponential(t, c).ok);
  // Nothing rising: no fit, and a slope of zero.
  const ExponentialFit z = fit_saturating_exponential(t, std::vector<double>(t.size(), 0.0));
  EXPECT_FALSE(z.ok);
  EXPECT_EQ(z.message, "no rise to fit");
  EXPECT_EQ(z.initial_slope, 0.0);
}
