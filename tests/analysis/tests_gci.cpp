#include <gtest/gtest.h>

#include <cmath>

#include "analysis/Gci.hpp"

using namespace bedshear;

TEST(Gci, CelikWorkedExample) {
  const double h[3] = {representative_size(1, 18000, 2), representative_size(1, 8000, 2),
                       representative_size(1, 4500, 2)};
  const double phi[3] = {6.063, 5.972, 5.863};
  const GciResult g = gci(h, phi);
  EXPECT_EQ(g.status, GciStatus::Monotone);
  EXPECT_NEAR(g.p, 1.53, 0.005);  // Celik et al. 2008, Table 1
  EXPECT_NEAR(g.phi_ext, 6.1685, 0.00005);
  EXPECT_NEAR(100 * g.gci_fine, 2.2, 0.05);
}

TEST(Gci, RecoversExactOrderOfSyntheticSequence) {
  // phi = 1 + 0.003 h^2 on h = 1, 1.5, 2.25: order 2 exactly, extrapolated value 1, and the
  // asymptotic ratio GCI32 / (r^p GCI21) = phi1 / phi2 (relative errors), close to 1.
  const double h[3] = {1, 1.5, 2.25};
  double phi[3];
  for (int i = 0; i < 3; ++i) phi[i] = 1 + 0.003 * h[i] * h[i];
  const GciResult g = gci(h, phi);
  EXPECT_NEAR(g.p, 2.0, 1e-10);
  EXPECT_NEAR(g.phi_ext, 1.0, 1e-12);
  EXPECT_NEAR(g.asymptotic, phi[0] / phi[1], 1e-10);
}

TEST(Gci, LogarithmicGrowthIsReportedAsNotConverging) {
  // A lid-corner force grows like ln(1/h): constant differences for a constant refinement ratio.
  const double h[3] = {0.25, 0.5, 1.0};
  double phi[3];
  for (int i = 0; i < 3; ++i) phi[i] = 2 + std::log(1 / h[i]);
  const GciResult g = gci(h, phi);
  EXPECT_EQ(g.status, GciStatus::Divergent);
  EXPECT_FALSE(g.message.empty());
}
