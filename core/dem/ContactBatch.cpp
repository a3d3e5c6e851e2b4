#include "dem/ContactBatch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bedshear {

// Every expression is written as in hertz_mindlin(), in the same order of operations, and the
// module is built without floating-point contraction: the batch and the single contact give the
// same bits. Conditions are selects, not branches, so that the loop vectorises (the module is
// built with -fno-math-errno and -fno-trapping-math, which let sqrt be a vector instruction and
// a division be computed in lanes whose result is not used). It is compiled for AVX-512, AVX2
// and the baseline, and the loader picks the widest the machine has: without contraction, all
// three give the same bits. Needs h > 0 (the window mean).
__attribute__((target_clones("avx512f", "avx2", "default"))) void ContactBatch::evaluate(double dt,
                                                                                         double h) {
  const int n = size();
  // The law's constants, per contact; with one law for all, filled once for every slot.
  if (!uniform_ || filled_ != uniform_) {
    for (int m = 0; m < (uniform_ ? capacity : n); ++m) {
      const LawCoefficients& c = uniform_ ? *uniform_ : *law_[m];
      kn_[m] = c.kn;
      kt_[m] = c.kt;
      cn_[m] = c.cn;
      ct_[m] = c.ct;
      mu_[m] = c.mu;
      floor_[m] = c.clip ? 0.0 : -std::numeric_limits<double>::infinity();
    }
    filled_ = uniform_;
  }
  // Geometry and kinematics of grain pairs, as contact_velocity() writes them.
  for (int m = 0; m < (pairs_ ? n : 0); ++m) {
    const double sx = n_v_.x[m], sy = n_v_.y[m], sz = n_v_.z[m];
    const double ri = ri_[m], rj = rj_[m], rsum = ri + rj;
    const double dist = std::sqrt(sx * sx + sy * sy + sz * sz);
    const double inv = 1.0 / dist;
    const double nx = inv * sx, ny = inv * sy, nz = inv * sz;
    const double ov = rsum - dist, li = ri - 0.5 * ov, lj = rj - 0.5 * ov;
    const double ax = li * wi_.x[m] + lj * wj_.x[m], ay = li * wi_.y[m] + lj * wj_.y[m],
                 az = li * wi_.z[m] + lj * wj_.z[m];
    vs_.x[m] -= ay * nz - az * ny;
    vs_.y[m] -= az * nx - ax * nz;
    vs_.z[m] -= ax * ny - ay * nx;
    const double bx = li * wie_.x[m] + lj * wje_.x[m], by = li * wie_.y[m] + lj * wje_.y[m],
                 bz = li * wie_.z[m] + lj * wje_.z[m];
    ve_.x[m] -= by * nz - bz * ny;
    ve_.y[m] -= bz * nx - bx * nz;
    ve_.z[m] -= bx * ny - by * nx;
    n_v_.x[m] = nx;
    n_v_.y[m] = ny;
    n_v_.z[m] = nz;
    d_[m] = ov;
    li_[m] = li;
    lj_[m] = lj;
    const double mi = r_eff_[m], mj = m_eff_[m];
    r_eff_[m] = ri * rj / rsum;
    m_eff_[m] = mi * mj / (mi + mj);
  }
  for (int m = 0; m < n; ++m) {
    const double nx = n_v_.x[m], ny = n_v_.y[m], nz = n_v_.z[m];
    const double d = d_[m];
    const double a = std::sqrt(r_eff_[m] * std::max(d, 0.0));
    const double b = std::sqrt(a * m_eff_[m]);
    const double ex = ve_.x[m], ey = ve_.y[m], ez = ve_.z[m];
    const double vn = ex * nx + ey * ny + ez * nz;
    // Damping: the series of the window mean (cn = 0 adds a signed zero), else flagged.
    const double u = 0.5 * h * vn;
    const bool series = damping_series_applies(d, u);
    double fn = kn_[m] * a * d + damping_series(cn_[m] * b, vn, u / d);
    fn = std::max(fn, floor_[m]);
    // Spring step, turned into the tangent plane by the series (flagged when it does not apply).
    const double sx = vs_.x[m], sy = vs_.y[m], sz = vs_.z[m];
    const double vsn = sx * nx + sy * ny + sz * nz;
    const double xx = xi_.x[m] + dt * (sx - vsn * nx);
    const double xy = xi_.y[m] + dt * (sy - vsn * ny);
    const double xz = xi_.z[m] + dt * (sz - vsn * nz);
    const double xi2 = xx * xx + xy * xy + xz * xz, xn = xx * nx + xy * ny + xz * nz;
    const double e = xn * xn / std::max(xi2, std::numeric_limits<double>::min());
    const double keep = spring_series(e);
    const double px = keep * (xx - xn * nx), py = keep * (xy - xn * ny), pz = keep * (xz - xn * nz);
    const double st = kt_[m] * a, gt = ct_[m] * b;
    const double fx = -st * px - gt * (ex - vn * nx);
    const double fy = -st * py - gt * (ey - vn * ny);
    const double fz = -st * pz - gt * (ez - vn * nz);
    // Coulomb: a sliding contact has its force capped and its spring set to carry it alone.
    const double cap = mu_[m] * std::fabs(fn);
    const double ft2 = fx * fx + fy * fy + fz * fz;
    const bool slide = ft2 > cap * cap;
    const double scale = cap / std::sqrt(ft2), back = -1.0 / st;
    const double gx = slide ? fx * scale : fx, gy = slide ? fy * scale : fy,
                 gz = slide ? fz * scale : fz;
    const bool redo = !series | !spring_series_applies(e);
    redo_[m] = redo ? 1.0 : 0.0;
    fn_[m] = fn;
    ft_.x[m] = gx;
    ft_.y[m] = gy;
    ft_.z[m] = gz;
    xo_.x[m] = slide ? back * gx : px;
    xo_.y[m] = slide ? back * gy : py;
    xo_.z[m] = slide ? back * gz : pz;
  }
  // The contacts to redo, listed without a branch (a branch per contact would mispredict).
  int nr = 0;
  for (int m = 0; m < n; ++m) {
    redo_list_[nr] = m;
    nr += redo_[m] != 0;
  }
  for (int r = 0; r < nr; ++r) {
    const int m = redo_list_[r];
    const LawCoefficients& c = law(m);
    const Vec3 nrm = get(n_v_, m), ve = get(ve_, m);
    if (d_[m] <= 0) {
      fn_[m] = window_damping(c, d_[m], dot(ve, nrm), r_eff_[m], m_eff_[m], h);
      put(ft_, m, {});
      put(xo_, m, {});
      continue;
    }
    Vec3 xi = get(xi_, m);
    const ContactForce f =
        hertz_mindlin(c, d_[m], nrm, r_eff_[m], m_eff_[m], get(vs_, m), ve, dt, h, xi);
    fn_[m] = f.fn;
    put(ft_, m, f.ft);
    put(xo_, m, xi);
  }
  // What the caller adds to the grains, as it would write it: F = fn n + ft, T = -l (n x ft).
  for (int m = 0; m < n; ++m) {
    const double nx = n_v_.x[m], ny = n_v_.y[m], nz = n_v_.z[m], fn = fn_[m];
    const double tx = ft_.x[m], ty = ft_.y[m], tz = ft_.z[m];
    f_.x[m] = fn * nx + tx;
    f_.y[m] = fn * ny + ty;
    f_.z[m] = fn * nz + tz;
    const double cx = ny * tz - nz * ty, cy = nz * tx - nx * tz, cz = nx * ty - ny * tx;
    const double li = li_[m], lj = lj_[m];
    ti_.x[m] = -(li * cx);
    ti_.y[m] = -(li * cy);
    ti_.z[m] = -(li * cz);
    tj_.x[m] = -(lj * cx);
    tj_.y[m] = -(lj * cy);
    tj_.z[m] = -(lj * cz);
  }
}

}  // namespace bedshear
