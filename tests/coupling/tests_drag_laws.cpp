// Drag laws against independent references: Stokes at alpha = 1 and Re -> 0, the Ergun and
// Carman-Kozeny pressure drops of dense beds (as drag in model A: alpha times the bed's pressure
// gradient, shared among phi / V_p grains per unit volume), and Di Felice's correlation written
// from his paper's Cd(Re) form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/Error.hpp"
#include "coupling/DragLaw.hpp"

namespace bedshear {
namespace {

constexpr double kMu = 0.651, kRho = 931, kD = 0.003;
const double kStokes = 3 * std::numbers::pi * kMu * kD;
const double kVp = std::numbers::pi / 6 * kD * kD * kD;

double K(const std::string& law, double alpha, double slip) {
  return make_drag_law(law)->coefficient({kD, alpha, slip, kRho, kMu});
}

TEST(DragLaws, StokesLimitOfAnIsolatedSphere) {
  for (const auto& name : drag_law_names()) {
    const double expected = name == "difelice" ? 0.96 : 1.0;  // 4.8^2 / 24 for Di Felice
    EXPECT_NEAR(K(name, 1.0, 1e-12) / kStokes, expected, 1e-5) << name;
    EXPECT_NEAR(K(name, 1.0, 0.0) / kStokes, expected, 1e-5) << name << " at zero slip";
  }
}

TEST(DragLaws, DiFeliceFromItsCdForm) {
  for (double alpha : {0.4, 0.7, 1.0})
    for (double slip : {1e-3, 0.05, 1.0}) {
      const double re = kRho * kD * alpha * slip / kMu;
      const double cd = std::pow(0.63 + 4.8 / std::sqrt(re), 2);
      const double chi = 3.7 - 0.65 * std::exp(-std::pow(1.5 - std::log10(re), 2) / 2);
      // F = Cd rho (pi d^2 / 4) alpha^2 |u - v|^2 / 2 * alpha^-chi (Di Felice 1994, Eq. 4)
      const double force = cd * kRho * std::numbers::pi * kD * kD / 4 * alpha * alpha * slip *
                           slip / 2 * std::pow(alpha, -chi);
      EXPECT_NEAR(K("difelice", alpha, slip) * slip / force, 1.0, 1e-12);
    }
}

// Drag per grain in model A from a bed pressure gradient dp/dx(U_s), U_s = alpha slip:
// alpha dp/dx V_p / phi.
double bed_drag_coefficient(double dpdx, double alpha, double slip) {
  return alpha * dpdx * kVp / (1 - alpha) / slip;
}

TEST(DragLaws, GidaspowDenseIsErgun) {
  for (double alpha : {0.4, 0.6, 0.8}) {
    const double phi = 1 - alpha, slip = 0.002, us = alpha * slip;
    const double dpdx = 150 * kMu * phi * phi * us / (alpha * alpha * alpha * kD * kD) +
                        1.75 * kRho * phi * us * us / (alpha * alpha * alpha * kD);
    EXPECT_NEAR(K("gidaspow", alpha, slip) / bed_drag_coefficient(dpdx, alpha, slip), 1.0, 1e-12);
  }
}

TEST(DragLaws, KochHillDenseCreepingIsCarmanKozeny) {
  for (double alpha : {0.4, 0.5, 0.6}) {
    const double phi = 1 - alpha, slip = 1e-12, us = alpha * slip;
    const double dpdx = 180 * kMu * phi * phi * us / (alpha * alpha * alpha * kD * kD);
    // F0 = 10 phi / alpha^3 is Carman-Kozeny; F3 adds 0.0673 + ... at Re ~ 1e-12: negligible.
    EXPECT_NEAR(K("kochhill", alpha, slip) / bed_drag_coefficient(dpdx, alpha, slip), 1.0, 1e-9);
  }
}

TEST(DragLaws, BeetstraCreepingFlow) {
  // Re -> 0: F = 10 phi / alpha^2 + alpha^2 (1 + 1.5 sqrt(phi)) (Beetstra et al. 2007, Eq. 13).
  for (double alpha : {0.4, 0.7, 0.95}) {
    const double phi = 1 - alpha;
    const double F = 10 * phi / (alpha * alpha) + alpha * alpha * (1 + 1.5 * std::sqrt(phi));
    EXPECT_NEAR(K("beetstra", alpha, 0.0) / (kStokes * alpha * F), 1.0, 1e-12);
  }
}

TEST(DragLaws, AllFiniteAndGrowingWithSolidFraction) {
  for (const auto& name : drag_law_names())
    for (double slip : {0.0, 1e-4, 0.1, 1.0}) {
      double previous = 0;
      for (double alpha : {1.0, 0.9, 0.7, 0.5, 0.36}) {
        const double k = K(name, alpha, slip);
        EXPECT_TRUE(std::isfinite(k)) << name;
        if (name != "stokes") {
          EXPECT_GT(k, previous) << name << " alpha " << alpha;
        }
        previous = k;
      }
    }
}

TEST(DragLaws, UnknownNameIsAnInputErrorNamingTheKey) {
  try {
    make_drag_law("difelise");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "drag.law");
    EXPECT_NE(std::string(e.what()).find("difelice"), std::string::npos);
  }
}

}  // namespace
}  // namespace bedshear
