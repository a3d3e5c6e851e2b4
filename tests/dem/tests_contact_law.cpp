// The contact law and the damping mapping as pure functions.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/HertzMindlin.hpp"
#include "dem/RayleighTime.hpp"
#include "dem/RestitutionDamping.hpp"

namespace bedshear {
namespace {

TEST(RestitutionDamping, KeptMappingIsExactForHertz) {
  for (double e : {0.051, 0.1, 0.5, 0.9, 0.98})
    EXPECT_NEAR(impact_restitution(restitution_beta(e), false), e, 1e-8 * e) << e;
  EXPECT_EQ(restitution_beta(1.0), 0.0);
}

TEST(RestitutionDamping, ClippedWithTsujiBetaGivesLiggghtsValue) {
  // LIGGGHTS limitForce on, e = 0.051 requested: 0.214 obtained (DESIGN section 1).
  EXPECT_NEAR(impact_restitution(restitution_beta(0.051), true), 0.214, 0.005);
}

TEST(RestitutionDamping, ClippedCalibrationReachesTheRequestedE) {
  for (double e : {0.051, 0.3, 0.9}) {
    const double b = calibrated_beta(e, true);
    EXPECT_LT(b, restitution_beta(e));  // more damping than the kept mapping
    EXPECT_NEAR(impact_restitution(b, true), e, 1e-8) << e;
  }
}

TEST(HertzMindlin, EffectiveModuliOfEqualMaterials) {
  const double E = 0.46e9, nu = 0.245;
  EXPECT_NEAR(effective_youngs(E, nu, E, nu), E / (2 * (1 - nu * nu)), 1e-6);
  EXPECT_NEAR(effective_shear(E, nu, E, nu), E / (4 * (2 - nu) * (1 + nu)), 1e-6);
}

TEST(HertzMindlin, ElasticForceAndCoulombCap) {
  PairLaw law{2.45e8, 1e8, 0.0, 0.5, 0.0, false};
  const Vec3 n{0, 0, 1};
  Vec3 xi{};
  const double d = 1e-6, R = 1e-3;
  // Large tangential speed: the spring would exceed mu F_n at once.
  const ContactForce f = hertz_mindlin(law, d, n, R, 1e-5, {1, 0, 0}, {1, 0, 0}, 1e-6, 1e-6, xi);
  EXPECT_NEAR(f.fn, 4.0 / 3.0 * 2.45e8 * std::sqrt(R) * std::pow(d, 1.5), 1e-12);
  EXPECT_NEAR(norm(f.ft), 0.5 * f.fn, 1e-12 * f.fn);
  EXPECT_LT(f.ft.x, 0.0);
  EXPECT_NEAR(norm(law.G_star * 8 * std::sqrt(R * d) * xi), 0.5 * f.fn, 1e-9 * f.fn);
}

TEST(HertzMindlin, StepAveragedDampingMatchesSampledInsideAContact) {
  PairLaw law{2.45e8, 1e8, 1.0, 0.5, 0.0, false};
  const Vec3 n{0, 0, 1}, v{0, 0, -0.05};  // approaching
  Vec3 xi1{}, xi2{};
  const double d = 2e-6, h = 1e-8;
  const ContactForce a = hertz_mindlin(law, d, n, 1e-3, 1e-5, v, v, 0, h, xi1);
  const ContactForce b = hertz_mindlin(law, d, n, 1e-3, 1e-5, v, v, 0, 0, xi2);
  EXPECT_NEAR(a.fn, b.fn, 1e-6 * b.fn);
  // At the onset (overlap smaller than the step's travel) the mean is the exact impulse.
  Vec3 xi3{};
  const double d0 = 0.2 * 0.05 * 1e-6;
  const ContactForce c = hertz_mindlin(law, d0, n, 1e-3, 1e-5, v, v, 0, 1e-6, xi3);
  const double C = std::sqrt(2 * 2.45e8 * std::sqrt(1e-3) * 1e-5);
  const double dp = d0 + 0.5 * 1e-6 * 0.05;
  EXPECT_NEAR(c.fn - 4.0 / 3.0 * 2.45e8 * std::sqrt(1e-3) * std::pow(d0, 1.5),
              0.8 * C * std::pow(dp, 1.25) / 1e-6, 1e-9);
}

TEST(HertzMindlin, RollingTorqueOpposesRelativeRotation) {
  PairLaw law{2.45e8, 1e8, 0.0, 0.5, 0.1, false};
  const Vec3 t = rolling_torque(law, 1e-3, 2.0, {0, 3, 0});
  EXPECT_NEAR(t.y, -0.1 * 1e-3 * 2.0, 1e-15);
  EXPECT_EQ(t.x, 0.0);
}

TEST(RayleighTime, PaperGlassSmallestGrain) {
  Material glass;  // defaults: the paper's glass
  // T_R = pi r sqrt(rho/G) / (0.1631 nu + 0.8766), r = 0.9 mm, G = E / (2 (1 + nu)).
  const double G = 0.46e9 / (2 * 1.245);
  const double tr = 3.14159265358979 * 0.9e-3 * std::sqrt(2500 / G) / (0.1631 * 0.245 + 0.8766);
  EXPECT_NEAR(rayleigh_time(0.9e-3, 2500, glass), tr, 1e-12);
  EXPECT_GT(0.2 * tr, 1e-6);  // the paper's step is below 20 % of it
}

}  // namespace
}  // namespace bedshear
