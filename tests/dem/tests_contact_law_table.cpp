// The contact-law table against the formulas written out by hand: Hertz's mixing rules, the
// means of restitution and friction, and Tsuji's damping beta = ln e / sqrt(ln^2 e + pi^2)
// (kept tensile force), damp = -2 sqrt(5/6) beta; and both effects read their laws from it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "dem/ContactLawTable.hpp"

using namespace bedshear;

namespace {

double tsuji_damping(double e) {
  const double l = std::log(e);
  return -2 * std::sqrt(5.0 / 6.0) * l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

std::vector<Material> two_materials() {
  Material a, b;
  a.youngs_modulus = 1e9;
  a.poisson_ratio = 0.25;
  a.restitution = 0.4;
  a.friction = 0.2;
  b.youngs_modulus = 3e9;
  b.poisson_ratio = 0.5;
  b.restitution = 0.8;
  b.friction = 0.6;
  b.rolling_friction = 0.1;
  return {a, b};
}

}  // namespace

TEST(ContactLawTable, GrainPairsMixTheMaterials) {
  const ContactLawTable t = ContactLawTable::grain_pairs(two_materials(), false);
  ASSERT_EQ(t.size(), 4u);
  const PairLaw& ab = t.law(1);  // (a, b)
  // 1/E* = (1 - 0.0625)/1e9 + (1 - 0.25)/3e9 = 1.1875e-9
  EXPECT_NEAR(ab.E_star, 1 / 1.1875e-9, 1e-6);
  // 1/G* = 2 (1.75)(1.25)/1e9 + 2 (1.5)(1.5)/3e9 = 5.875e-9
  EXPECT_NEAR(ab.G_star, 1 / 5.875e-9, 1e-6);
  EXPECT_NEAR(ab.damp, tsuji_damping(0.6), 1e-12);
  EXPECT_DOUBLE_EQ(ab.mu, 0.4);
  EXPECT_DOUBLE_EQ(ab.mu_roll, 0.05);
  EXPECT_EQ(t.law(2).E_star, ab.E_star);  // (b, a): symmetric
  EXPECT_NEAR(t.law(0).damp, tsuji_damping(0.4), 1e-12);
  EXPECT_TRUE(t.any_rolling());
  EXPECT_EQ(t.coefficients(1).kn, 4.0 / 3.0 * ab.E_star);
}

TEST(ContactLawTable, WallsUseTheGrainsRestitutionAndTheirConvention) {
  const auto m = two_materials();
  const ContactLawTable rigid = ContactLawTable::walls(m, false, true, -1);
  EXPECT_NEAR(rigid.law(0).E_star, 1e9 / 0.9375, 1e-6);             // E / (1 - nu^2)
  EXPECT_NEAR(rigid.law(0).G_star, 1e9 / (2 * 1.75 * 1.25), 1e-6);  // E / (2 (2-nu)(1+nu))
  EXPECT_NEAR(rigid.law(1).damp, tsuji_damping(0.8), 1e-12);
  const ContactLawTable own = ContactLawTable::walls(m, false, false, -1);
  EXPECT_NEAR(own.law(0).E_star, 1e9 / (2 * 0.9375), 1e-6);  // a half-space of itself
  const ContactLawTable of_b = ContactLawTable::walls(m, false, false, 1);
  EXPECT_EQ(of_b.law(0).E_star, ContactLawTable::grain_pairs(m, false).law(1).E_star);
}

TEST(ContactLawTable, ClippedDampingIsTheCalibratedOne) {
  // Clipping the normal force needs more damping for the same e.
  EXPECT_EQ(restitution_damping(1.0, true), 0.0);
  EXPECT_NEAR(restitution_damping(0.051, false), tsuji_damping(0.051), 1e-12);
  EXPECT_GT(restitution_damping(0.051, true), restitution_damping(0.051, false));
}
