// The contact law and the damping mapping as pure functions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "dem/ContactBatch.hpp"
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
  // LIGGGHTS limitForce on, e = 0.051 requested: 0.214 obtained (docs/dem.md).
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
  const ContactForce f =
      hertz_mindlin(coefficients(law), d, n, R, 1e-5, {1, 0, 0}, {1, 0, 0}, 1e-6, 1e-6, xi);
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
  const ContactForce a = hertz_mindlin(coefficients(law), d, n, 1e-3, 1e-5, v, v, 0, h, xi1);
  const ContactForce b = hertz_mindlin(coefficients(law), d, n, 1e-3, 1e-5, v, v, 0, 0, xi2);
  EXPECT_NEAR(a.fn, b.fn, 1e-6 * b.fn);
  // At the onset (overlap smaller than the step's travel) the mean is the exact impulse.
  Vec3 xi3{};
  const double d0 = 0.2 * 0.05 * 1e-6;
  const ContactForce c = hertz_mindlin(coefficients(law), d0, n, 1e-3, 1e-5, v, v, 0, 1e-6, xi3);
  const double C = std::sqrt(2 * 2.45e8 * std::sqrt(1e-3) * 1e-5);
  const double dp = d0 + 0.5 * 1e-6 * 0.05;
  EXPECT_NEAR(c.fn - 4.0 / 3.0 * 2.45e8 * std::sqrt(1e-3) * std::pow(d0, 1.5),
              0.8 * C * std::pow(dp, 1.25) / 1e-6, 1e-9);
}

TEST(HertzMindlin, WindowSeriesEqualsTheExactMeanInsideAContact) {
  // The series used where the window is short against the overlap (|x| = h|vn|/(2d) < 0.01)
  // against the exact mean 4/5 C [d+^(5/4) - d-^(5/4)] / h in long double.
  const PairLaw law{2.45e8, 1e8, 0.7, 0.5, 0.0, false};
  const LawCoefficients c = coefficients(law);
  const double d = 3e-6, h = 1e-6, r_eff = 1e-3, m_eff = 1e-5;
  const double g_n = c.cn * std::sqrt(std::sqrt(r_eff * d) * m_eff);
  const long double C = c.cn * std::sqrt(std::sqrt(1e-3L) * 1e-5L);
  for (double x : {1e-4, 1e-3, 5e-3, 0.0099}) {  // (smaller: the reference cancels)
    const double vn = -2 * x * d / h;
    const long double dp = d - 0.5L * h * vn, dm = d + 0.5L * h * vn;
    const long double exact = 0.8L * C * (std::pow(dp, 1.25L) - std::pow(dm, 1.25L)) / h;
    const double f = normal_damping(c, d, vn, g_n, r_eff, m_eff, h);
    EXPECT_NEAR(f, static_cast<double>(exact), 1e-14 * std::fabs(static_cast<double>(exact))) << x;
  }
}

TEST(HertzMindlin, TurnedSpringKeepsItsLengthInTheTangentPlane) {
  const Vec3 n{0, 0.6, 0.8};
  const Vec3 base{1e-7, 2e-7, -1.5e-7};
  for (double tilt : {0.0, 1e-8, 1e-4, 0.009, 0.3, 2.0}) {  // series and exact branches
    const Vec3 xi = base - dot(base, n) * n + tilt * 1e-7 * n;
    const Vec3 t = tangent_spring(xi, n);
    const Vec3 p = xi - dot(xi, n) * n;
    const Vec3 want = (norm(xi) / norm(p)) * p;
    EXPECT_NEAR(norm(t - want), 0.0, 4e-16 * norm(want)) << tilt;
    EXPECT_NEAR(dot(t, n), 0.0, 1e-22) << tilt;
  }
  EXPECT_EQ(tangent_spring({0, 0, 0}, n), (Vec3{0, 0, 0}));
}

TEST(ContactBatch, GivesTheBitsOfSingleContacts) {
  // Contacts of every kind (approaching, receding, at the start of contact, sticking, sliding, a
  // frame turned far, only the damping window), kept and clipped, as grain pairs and as resolved
  // contacts, with one law for the batch or one per contact: the batch equals hertz_mindlin() /
  // window_damping() bit for bit.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  auto vec = [&](double s) { return Vec3{s * u(rng), s * u(rng), s * u(rng)}; };
  const double dt = 1e-6, h = 1e-6;
  for (bool clip : {false, true})
    for (bool pairs : {true, false})
      for (bool uniform : {false, true}) {  // one law set for the batch, or one per contact
        const LawCoefficients law = coefficients(PairLaw{2.45e8, 1e8, 1.2, 0.5, 0.0, clip});
        const LawCoefficients* own = uniform ? nullptr : &law;
        ContactBatch batch;
        batch.set_law(uniform ? &law : nullptr);
        std::vector<ContactForce> want;
        std::vector<Vec3> want_xi;
        for (int m = 0; m < ContactBatch::capacity; ++m) {
          const double ri = 1e-3 * (1 + 0.2 * u(rng)), rj = 1e-3 * (1 + 0.2 * u(rng));
          const double mi = 1e-5 * (1 + 0.2 * u(rng)), mj = 1e-5 * (1 + 0.2 * u(rng));
          // m % 5: start of a contact; m % 11: apart, within the damping window.
          const double d =
              m % 11 == 0 ? -2e-8 : (m % 5 == 0 ? 1e-9 * (1 + u(rng)) : 1e-6 * (2 + u(rng)));
          const double vscale = m % 3 == 0 ? 0.5 : 1e-3;  // m % 3: sliding
          Vec3 sep = vec(1);
          sep = ((ri + rj - d) / norm(sep)) * sep;
          if (m % 11 == 0) sep = (ri + rj - d) * (Vec3{0, 0, 1});
          const Vec3 dv = vec(vscale) + (m % 11 == 0 ? Vec3{0, 0, -0.1} : Vec3{});
          const Vec3 dve = dv + vec(1e-4), wi = vec(10), wj = vec(10);
          const Vec3 wie = wi + vec(0.1), wje = wj + vec(0.1);
          const Vec3 xi = m % 7 == 0 ? vec(1e-6) : vec(1e-8);  // m % 7: spring off the plane
          const double dist = std::sqrt(norm2(sep));
          const Vec3 nrm = (1.0 / dist) * sep;
          const double ov = ri + rj - dist, li = ri - 0.5 * ov, lj = rj - 0.5 * ov;
          const double r_eff = ri * rj / (ri + rj), m_eff = mi * mj / (mi + mj);
          const Vec3 vs = contact_velocity(dv, {}, wi, wj, li, lj, nrm);
          const Vec3 vest = contact_velocity(dve, {}, wie, wje, li, lj, nrm);
          if (pairs)
            batch.add_pair(m, 0, 1, sep,
                           {ri, rj, r_eff, m_eff, dv, dve, wi, wj, wie, wje, xi, own});
          else
            batch.add_contact(m, 0, ov, {nrm, li, vs, vest, r_eff, m_eff, xi, own});
          Vec3 x = xi;
          if (ov > 0) {
            want.push_back(hertz_mindlin(law, ov, nrm, r_eff, m_eff, vs, vest, dt, h, x));
          } else {
            want.push_back({window_damping(law, ov, dot(vest, nrm), r_eff, m_eff, h), {}});
            x = {};
          }
          want_xi.push_back(x);
        }
        batch.evaluate(dt, h);
        int windows = 0;
        for (int m = 0; m < batch.size(); ++m) {
          ASSERT_EQ(batch.fn(m), want[m].fn) << m;
          ASSERT_EQ(batch.ft(m), want[m].ft) << m;
          ASSERT_EQ(batch.xi(m), want_xi[m]) << m;
          windows += !batch.touching(m) && batch.fn(m) != 0;
        }
        EXPECT_GT(windows, 0);  // the window-only pairs did get their damping
      }
}

TEST(HertzMindlin, RollingTorqueOpposesRelativeRotation) {
  PairLaw law{2.45e8, 1e8, 0.0, 0.5, 0.1, false};
  const Vec3 t = rolling_torque(law.mu_roll, 1e-3, 2.0, {0, 3, 0});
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
