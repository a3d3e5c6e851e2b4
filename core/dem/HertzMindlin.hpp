#pragma once
// Hertz-Mindlin contact law with tangential history, as LIGGGHTS's `hertz` + `tangential history`
// (Di Renzo & Di Maio 2004; Tsuji, Tanaka & Ishida 1992 for the damping):
//   k_n = 4/3 E* sqrt(R* d) (secant: F_el = k_n d),  S_n = 2 E* sqrt(R* d),  S_t = 8 G* sqrt(R* d)
//   F_n = k_n d - g_n v_n,   g_n = -2 sqrt(5/6) beta sqrt(S_n m*)   (beta from RestitutionDamping)
//   F_t = -S_t xi - g_t v_t, g_t = -2 sqrt(5/6) beta sqrt(S_t m*),  |F_t| <= mu |F_n|
// The normal damping g_n(d) d' = C d^(1/4) d' = d/dt (4/5 C d^(5/4)) is a time derivative, so it
// is applied as its exact mean over the step centred on the evaluation, with the overlap
// extrapolated linearly (d +- d' h/2, clipped at 0):
//   F_damp = 4/5 C [d+^(5/4) - d-^(5/4)] / h.
// It equals C d^(1/4) d' to O(h^2) inside a contact and removes the O(h^(5/4)) impulse error of
// sampling d^(1/4) where it is not smooth, at the start and end of the contact (e = 0.051 at
// dt = 1e-6 s: +0.7 % kept, +1.7 % clipped when sampled; see docs/dem.md).
// Pure functions of the overlap, the relative velocities and the pair coefficients: no state
// other than the tangential spring xi, which the caller owns.
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/Vec3.hpp"

namespace bedshear {

// Constants of one material pair (or material and wall), precomputed once.
struct PairLaw {
  double E_star = 0;   // Pa, effective Young's modulus
  double G_star = 0;   // Pa, effective shear modulus
  double damp = 0;     // -2 sqrt(5/6) beta  (>= 0), beta from the (calibrated) restitution
  double mu = 0;       // Coulomb sliding friction
  double mu_roll = 0;  // rolling resistance (constant directional torque), 0: off
  bool clip = false;   // true: the normal force is clipped at zero (no attraction at the end)
};

// E* and G* of two materials (LIGGGHTS's mixing rules, docs/dem.md).
inline double effective_youngs(double E1, double nu1, double E2, double nu2) {
  return 1.0 / ((1 - nu1 * nu1) / E1 + (1 - nu2 * nu2) / E2);
}
inline double effective_shear(double E1, double nu1, double E2, double nu2) {
  return 1.0 / (2 * (2 - nu1) * (1 + nu1) / E1 + 2 * (2 - nu2) * (1 + nu2) / E2);
}

// The law's constants in powers of the contact radius a = sqrt(R* d) and of b = sqrt(a m*):
//   F_el = kn a d,  S_t = kt a,  g_n = cn b,  g_t = ct b
// (g_n = damp sqrt(S_n m*) = damp sqrt(2 E*) b), so that a contact costs three square roots
// (distance, a, b) whatever its radii and masses.
struct LawCoefficients {
  double kn = 0, kt = 0, cn = 0, ct = 0;
  double mu = 0, mu_roll = 0;
  bool clip = false;
};
inline LawCoefficients coefficients(const PairLaw& l) {
  return {4.0 / 3.0 * l.E_star,
          8 * l.G_star,
          l.damp * std::sqrt(2 * l.E_star),
          l.damp * std::sqrt(8 * l.G_star),
          l.mu,
          l.mu_roll,
          l.clip};
}

// Inside a contact the window's half travel u = h vn / 2 is small against d, and the exact mean
// is its series in x = u / d (the odd Taylor terms of d^(5/4)):
//   -g_n vn [1 - x^2/32 - 231 x^4/30720 - ...]
// whose next term, 3.2e-3 x^6, is below 4e-15 for |x| < 0.01, where the series is used: no
// fourth roots, and more accurate than the difference of two close d^(5/4).
inline bool damping_series_applies(double d, double u) {
  return std::fabs(u) < 0.01 * d;
}
inline double damping_series(double g_n, double vn, double x) {
  const double x2 = x * x;
  return -g_n * vn * (1 - x2 * (1.0 / 32 + x2 * (231.0 / 30720)));
}

// Normal damping force (> 0 repulsive) for overlap d (may be <= 0), normal relative velocity vn
// (< 0 approaching) and g_n = cn b (0 if d <= 0): the mean over the step window
// [t - h/2, t + h/2] described above. It is nonzero also just before and just after the
// contact, when the window overlaps it; h = 0 gives the sampled g_n d'.
inline double normal_damping(const LawCoefficients& c, double d, double vn, double g_n,
                             double r_eff, double m_eff, double h) {
  if (c.cn <= 0) return 0;
  if (h <= 0) return d > 0 ? -g_n * vn : 0.0;
  const double u = 0.5 * h * vn;
  if (damping_series_applies(d, u)) return damping_series(g_n, vn, u / d);
  // g_n = C d^(1/4) with C = cn sqrt(sqrt(R*) m*).
  const double C = c.cn * std::sqrt(std::sqrt(r_eff) * m_eff);
  const double dp = std::max(d - u, 0.0), dm = std::max(d + u, 0.0);
  return 0.8 * C * (dp * std::sqrt(std::sqrt(dp)) - dm * std::sqrt(std::sqrt(dm))) / h;
}

// The damping impulse of a pair whose window touches the contact while the grains do not
// overlap at t (d <= 0, |d| < h |vn| / 2): no spring, no friction; clipped if asked.
inline double window_damping(const LawCoefficients& c, double d, double vn, double r_eff,
                             double m_eff, double h) {
  if (h <= 0 || d + 0.5 * h * std::fabs(vn) <= 0) return 0;
  const double f = normal_damping(c, d, vn, 0.0, r_eff, m_eff, h);
  return c.clip && f < 0 ? 0.0 : f;
}

// |xi| / |p| for the spring xi turned into the plane normal to n, p = xi - (xi.n) n:
// |p|^2 = |xi|^2 (1 - e), e = (xi.n)^2 / |xi|^2. The frame turns by about sqrt(e) radians in a
// step, so e is tiny and (1 - e)^(-1/2) is its binomial series, whose remainder after e^3 is
// below 3e-17 for e < 1e-4, where it is used (no root, no division by |p|).
inline bool spring_series_applies(double e) {
  return e < 1e-4;
}
inline double spring_series(double e) {
  return 1 + e * (0.5 + e * (0.375 + e * 0.3125));
}
inline Vec3 tangent_spring(const Vec3& xi, const Vec3& n) {
  const double xi2 = norm2(xi), xn = dot(xi, n);
  const Vec3 p = xi - xn * n;
  const double e = xn * xn / std::max(xi2, std::numeric_limits<double>::min());  // 0 if xi = 0
  if (spring_series_applies(e)) return spring_series(e) * p;
  const double p2 = norm2(p);
  return p2 > 0 ? std::sqrt(xi2 / p2) * p : Vec3{};
}

// The force of one contact. Inputs: overlap d > 0, unit normal n (pointing towards grain i),
// effective radius and mass, relative contact-point velocities of i with respect to j: `v_step`
// (mid-step, integrates the spring over `dt`) and `v_est` (full-step estimate, for the damping),
// the time step h of the damping mean (h = 0: sampled). Updates xi; returns the normal force
// (signed, > 0 repulsive) and F_t on i. ContactBatch evaluates many contacts with this same
// arithmetic, operation for operation.
struct ContactForce {
  double fn;  // N, along n, on grain i
  Vec3 ft;    // N, on grain i
};

inline ContactForce hertz_mindlin(const LawCoefficients& c, double d, const Vec3& n, double r_eff,
                                  double m_eff, const Vec3& v_step, const Vec3& v_est, double dt,
                                  double h, Vec3& xi) {
  const double a = std::sqrt(r_eff * d);  // contact radius
  const double b = std::sqrt(a * m_eff);
  const double vn = dot(v_est, n);  // < 0 approaching: d' = -vn
  double fn = c.kn * a * d + normal_damping(c, d, vn, c.cn * b, r_eff, m_eff, h);
  if (c.clip && fn < 0) fn = 0;

  // Spring: integrate the mid-step tangential velocity, then turn xi into the tangent plane
  // keeping its length (the contact frame turns with the grains).
  const double vsn = dot(v_step, n);
  xi = tangent_spring(xi + dt * (v_step - vsn * n), n);
  // Coulomb: the trial force (spring and damping) is capped at mu |F_n|. When sliding, the
  // spring is set to carry the capped force alone (Luding 2008), so the trial force of the next
  // step keeps the sliding direction and the friction impulse while sliding is exactly mu times
  // the normal one (keeping the damping's share in the spring instead, as LAMMPS does, leaves a
  // spring that pushes forward as the contact unloads: 15 % less spin at e = 0.5).
  const double st = c.kt * a;
  Vec3 ft = -st * xi - (c.ct * b) * (v_est - vn * n);
  const double cap = c.mu * std::fabs(fn);
  const double ft2 = norm2(ft);
  if (ft2 > cap * cap) {
    ft *= cap / std::sqrt(ft2);
    xi = (-1.0 / st) * ft;
  }
  return {fn, ft};
}

// Relative velocity of the contact point of i with respect to j (n points from j to i).
inline Vec3 contact_velocity(const Vec3& vi, const Vec3& vj, const Vec3& wi, const Vec3& wj,
                             double ri, double rj, const Vec3& n) {
  return vi - vj - cross(ri * wi + rj * wj, n);
}

// Constant directional torque rolling resistance (LIGGGHTS `rolling_friction cdt`, Zhou et al.
// 1999): T_i = -mu_r R* |F_n| w_rel/|w_rel|, w_rel = w_i - w_j; grain j gets -T_i.
inline Vec3 rolling_torque(double mu_roll, double r_eff, double fn, const Vec3& w_rel) {
  const double w = norm(w_rel);
  if (mu_roll <= 0 || w <= 0) return {};
  return (-mu_roll * r_eff * std::fabs(fn) / w) * w_rel;
}

}  // namespace bedshear
