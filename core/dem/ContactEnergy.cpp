#include "dem/ContactEnergy.hpp"

#include <algorithm>
#include <cmath>

namespace bedshear {

void tally_contact_energy(const ContactBatch& b, double dt, const Vec3* w, EnergyTally& t) {
  for (int m = 0; m < b.size(); ++m) {
    const Vec3 n = b.normal(m), v = b.v_est(m), ft = b.ft(m);
    const double fn = b.fn(m), vn = dot(v, n);
    t.contact_power += fn * vn + dot(ft, v);
    const LawCoefficients& c = b.law(m);
    if (!b.touching(m)) {  // the damping window alone
      t.damping -= fn * vn;
      // A spring the step started with is gone: its stiffness fell to zero with the overlap.
      const Vec3 vs = b.v_step(m);
      const double a0 = std::sqrt(b.r_eff(m) * std::max(b.overlap(m) + dt * dot(vs, n), 0.0));
      t.stiffening -= 0.5 * c.kt * a0 * norm2(b.xi_before(m));
      continue;
    }
    const double d = b.overlap(m), a = std::sqrt(b.r_eff(m) * d), f_el = c.kn * a * d;
    const Vec3 xi = b.xi(m), vt = v - vn * n;
    t.elastic_normal += 0.4 * f_el * d;
    t.elastic_tangential += 0.5 * c.kt * a * norm2(xi);
    t.damping -= (fn - f_el) * vn + dot(ft + (c.kt * a) * xi, vt);
    if (dt > 0) {  // a step was taken (not the evaluation at the state's own time)
      const Vec3 vs = b.v_step(m), xi0 = b.xi_before(m);
      const double vsn = dot(vs, n);
      const Vec3 trial = tangent_spring(xi0 + dt * (vs - vsn * n), n);
      t.friction -= dot(ft, trial - xi);
      t.spring_step += 0.5 * c.kt * a * norm2(xi - tangent_spring(xi0, n));
      // The overlap the step started from, d + dt v_n (v_n of the mid-step velocity the drift
      // used), and the spring's stiffness there.
      const double a0 = std::sqrt(b.r_eff(m) * std::max(d + dt * vsn, 0.0));
      t.stiffening += 0.5 * c.kt * (a - a0) * norm2(xi0);
    }
    if (c.mu_roll > 0) {
      const Vec3 wr = b.j(m) < 0 ? w[b.i(m)] : w[b.i(m)] - w[b.j(m)];
      const Vec3 tr = rolling_torque(c.mu_roll, b.r_eff(m), fn, wr);
      t.contact_power += dot(tr, wr);
      t.rolling -= dot(tr, wr);
    }
  }
}

}  // namespace bedshear
