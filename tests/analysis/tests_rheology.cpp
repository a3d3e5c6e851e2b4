// Rheology profiles and the Shields number on profiles with closed-form answers.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/Rheology.hpp"
#include "analysis/Shields.hpp"

using namespace bedshear::analysis;

TEST(Rheology, RigidShearAndUniformBedGiveTheAnalyticProfiles) {
  const ZBins bins{0, 0.5e-3, 40};  // 20 mm
  const double rate = 3.0, phi0 = 0.58, tau0 = 2.5;
  std::vector<double> phi, vx, tau;
  for (int k = 0; k < bins.count; ++k) {
    phi.push_back(phi0);
    vx.push_back(rate * bins.centre(k));
    tau.push_back(tau0);
  }
  const RheologyInputs in{2500, 931, 0.651, 9.81, 2.4e-3, 12.0, 0.1};
  const Rheology r = rheology(bins, phi, vx, tau, in);
  const double dr = (2500 - 931) * 9.81;
  for (int k = 0; k < bins.count; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    EXPECT_NEAR(r.shear_rate[kk], rate, 1e-11) << k;
    EXPECT_NEAR(r.strain[kk], rate * 12.0, 1e-10);
    // P_p = (rho_p - rho_f) g (0.1 d + phi0 (H - z)) for a uniform bed up to H = 20 mm.
    const double pp = dr * (0.1 * 2.4e-3 + phi0 * (20e-3 - bins.centre(k)));
    EXPECT_NEAR(r.confinement[kk], pp, 1e-12 * pp) << k;
    EXPECT_NEAR(r.viscous_number[kk], 0.651 * rate / pp, 1e-11 * 0.651 * rate / pp);
    EXPECT_NEAR(r.effective_viscosity[kk], tau0 / rate, 1e-11);
  }
}

TEST(Shields, PapersBedAtTheHighestLidSpeed) {
  // eta = 0.651 Pa s, U = 106 mm/s, h_f = 5.5 mm, d = 2.4 mm, glass in the paper's oil, a
  // surface moving at 6 mm/s: gamma_f = 0.100 / 5.5e-3 = 18.18 1/s,
  // theta = 0.651 * 18.18 / (1569 * 9.81 * 2.4e-3) = 0.3204.
  const Shields s = shields_number({0.651, 2500, 931, 9.81, 2.4e-3, 0.106, 30e-3, 24.5e-3, 0.006});
  EXPECT_NEAR(s.film, 5.5e-3, 1e-15);
  EXPECT_NEAR(s.shear_rate, 0.100 / 5.5e-3, 1e-10);
  EXPECT_NEAR(s.theta, 0.651 * (0.100 / 5.5e-3) / (1569 * 9.81 * 2.4e-3), 1e-12);
  EXPECT_NEAR(s.theta, 0.3204, 5e-5);
  EXPECT_NEAR(s.theta_lid, 0.651 * (0.106 / 5.5e-3) / (1569 * 9.81 * 2.4e-3), 1e-12);
}
