#include "dem/ContactBatch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bedshear {

// One pass over the batch: geometry (for grain pairs, as contact_velocity() writes it), the law,
// and what the caller adds to the grains: F = fn n + ft and T = -l (n x ft) on each body.
// Inlined into each instruction-set clone of evaluate().
template <bool Pairs, bool Uniform>
[[gnu::always_inline]] inline void ContactBatch::sweep(double dt, double h) {
  const int n = size();
  const double kn1 = uniform_ ? uniform_->kn : 0, kt1 = uniform_ ? uniform_->kt : 0,
               cn1 = uniform_ ? uniform_->cn : 0, ct1 = uniform_ ? uniform_->ct : 0,
               mu1 = uniform_ ? uniform_->mu : 0,
               floor1 = uniform_ && uniform_->clip ? 0.0 : -std::numeric_limits<double>::infinity();
  for (int m = 0; m < n; ++m) {
    const double r_eff = r_eff_[m], m_eff = m_eff_[m];
    double nx, ny, nz, d, li, lj, sx, sy, sz, ex, ey, ez;
    if constexpr (Pairs) {
      const double cx = n_v_.x[m], cy = n_v_.y[m], cz = n_v_.z[m];
      const double ri = ri_[m], rj = rj_[m], rsum = ri + rj;
      const double dist = std::sqrt(cx * cx + cy * cy + cz * cz);
      const double inv = 1.0 / dist;
      nx = inv * cx;
      ny = inv * cy;
      nz = inv * cz;
      d = rsum - dist;
      li = ri - 0.5 * d;
      lj = rj - 0.5 * d;
      const double ax = li * wi_.x[m] + lj * wj_.x[m], ay = li * wi_.y[m] + lj * wj_.y[m],
                   az = li * wi_.z[m] + lj * wj_.z[m];
      sx = vs_.x[m] - (ay * nz - az * ny);
      sy = vs_.y[m] - (az * nx - ax * nz);
      sz = vs_.z[m] - (ax * ny - ay * nx);
      const double bx = li * wie_.x[m] + lj * wje_.x[m], by = li * wie_.y[m] + lj * wje_.y[m],
                   bz = li * wie_.z[m] + lj * wje_.z[m];
      ex = ve_.x[m] - (by * nz - bz * ny);
      ey = ve_.y[m] - (bz * nx - bx * nz);
      ez = ve_.z[m] - (bx * ny - by * nx);
      // Kept for the contacts to redo and for the accessors.
      n_v_.x[m] = nx;
      n_v_.y[m] = ny;
      n_v_.z[m] = nz;
      vs_.x[m] = sx;
      vs_.y[m] = sy;
      vs_.z[m] = sz;
      ve_.x[m] = ex;
      ve_.y[m] = ey;
      ve_.z[m] = ez;
      d_[m] = d;
      li_[m] = li;
      lj_[m] = lj;
    } else {
      nx = n_v_.x[m];
      ny = n_v_.y[m];
      nz = n_v_.z[m];
      d = d_[m];
      li = li_[m];
      lj = lj_[m];
      sx = vs_.x[m];
      sy = vs_.y[m];
      sz = vs_.z[m];
      ex = ve_.x[m];
      ey = ve_.y[m];
      ez = ve_.z[m];
    }
    const double kn = Uniform ? kn1 : kn_[m], kt = Uniform ? kt1 : kt_[m],
                 cn = Uniform ? cn1 : cn_[m], ct = Uniform ? ct1 : ct_[m],
                 mu = Uniform ? mu1 : mu_[m], floor = Uniform ? floor1 : floor_[m];
    const double a = std::sqrt(r_eff * std::max(d, 0.0));
    const double b = std::sqrt(a * m_eff);
    const double vn = ex * nx + ey * ny + ez * nz;
    // Damping: the series of the window mean (cn = 0 adds a signed zero), else flagged.
    const double u = 0.5 * h * vn;
    const bool series = damping_series_applies(d, u);
    double fn = kn * a * d + damping_series(cn * b, vn, u / d);
    fn = std::max(fn, floor);
    // Spring step, turned into the tangent plane by the series (flagged when it does not apply).
    const double vsn = sx * nx + sy * ny + sz * nz;
    const double xx = xi_.x[m] + dt * (sx - vsn * nx);
    const double xy = xi_.y[m] + dt * (sy - vsn * ny);
    const double xz = xi_.z[m] + dt * (sz - vsn * nz);
    const double xi2 = xx * xx + xy * xy + xz * xz, xn = xx * nx + xy * ny + xz * nz;
    const double e = xn * xn / std::max(xi2, std::numeric_limits<double>::min());
    const double keep = spring_series(e);
    const double px = keep * (xx - xn * nx), py = keep * (xy - xn * ny), pz = keep * (xz - xn * nz);
    const double st = kt * a, gt = ct * b;
    const double fx = -st * px - gt * (ex - vn * nx);
    const double fy = -st * py - gt * (ey - vn * ny);
    const double fz = -st * pz - gt * (ez - vn * nz);
    // Coulomb: a sliding contact has its force capped and its spring set to carry it alone.
    const double cap = mu * std::fabs(fn);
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
    put_loads(m, fn, nx, ny, nz, gx, gy, gz, li, lj);
  }
}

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
  // The law's constants per contact, when the contacts name their own laws.
  if (!uniform_) {
    for (int m = 0; m < n; ++m) {
      const LawCoefficients& c = *law_[m];
      kn_[m] = c.kn;
      kt_[m] = c.kt;
      cn_[m] = c.cn;
      ct_[m] = c.ct;
      mu_[m] = c.mu;
      floor_[m] = c.clip ? 0.0 : -std::numeric_limits<double>::infinity();
    }
  }
  if (pairs_)
    uniform_ ? sweep<true, true>(dt, h) : sweep<true, false>(dt, h);
  else
    uniform_ ? sweep<false, true>(dt, h) : sweep<false, false>(dt, h);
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
    } else {
      Vec3 xi = get(xi_, m);
      const ContactForce f =
          hertz_mindlin(c, d_[m], nrm, r_eff_[m], m_eff_[m], get(vs_, m), ve, dt, h, xi);
      fn_[m] = f.fn;
      put(ft_, m, f.ft);
      put(xo_, m, xi);
    }
    put_loads(m, fn_[m], nrm.x, nrm.y, nrm.z, ft_.x[m], ft_.y[m], ft_.z[m], li_[m], lj_[m]);
  }
}

}  // namespace bedshear
