#include "dem/RestitutionDamping.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "common/Error.hpp"

namespace bedshear {

double restitution_beta(double e) {
  if (!(e > 0 && e <= 1))
    throw InputError("restitution", "e = " + std::to_string(e) + " is outside (0, 1]",
                     "give a coefficient of restitution in (0, 1]");
  if (e == 1) return 0;
  const double l = std::log(e);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

namespace {

struct Impact {
  double c;  // -sqrt(5) beta
  bool clipped;
};

double scaled_force(const Impact& p, const double y[2]) {
  const double s = std::max(y[0], 0.0);
  return std::pow(s, 1.5) + p.c * std::pow(s, 0.25) * y[1];
}

int rhs(double, const double y[], double f[], void* params) {
  const Impact& p = *static_cast<const Impact*>(params);
  double force = scaled_force(p, y);
  if (p.clipped && force < 0) force = 0;
  f[0] = y[1];
  f[1] = -force;
  return GSL_SUCCESS;
}

// The end-of-contact indicator: changes sign from + to - when the rebound ends.
double indicator(const Impact& p, const double y[2]) {
  return p.clipped ? scaled_force(p, y) : y[0];
}

}  // namespace

double impact_restitution(double beta, bool clipped) {
  Impact p{-std::sqrt(5.0) * beta, clipped};
  gsl_odeiv2_system sys{rhs, nullptr, 2, &p};
  gsl_odeiv2_driver* drv =
      gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6, 1e-13, 1e-12);
  double t = 0, y[2] = {0, 1};
  const double h = 2e-3;  // scaled contact time is about 3.2
  double result = NAN;
  for (int k = 0; k < 100000; ++k) {
    const double t0 = t, y0[2] = {y[0], y[1]};
    if (gsl_odeiv2_driver_apply(drv, &t, t0 + h, y) != GSL_SUCCESS) break;
    if (y[1] < 0 && indicator(p, y) <= 0) {
      // Bisect the end of contact inside [t0, t0 + h].
      double lo = 0, hi = h;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        double tm = t0, ym[2] = {y0[0], y0[1]};
        gsl_odeiv2_driver_reset(drv);
        gsl_odeiv2_driver_apply(drv, &tm, t0 + mid, ym);
        if (indicator(p, ym) <= 0) {
          hi = mid;
          result = -ym[1];
        } else {
          lo = mid;
        }
      }
      if (std::isnan(result)) result = -y[1];
      break;
    }
  }
  gsl_odeiv2_driver_free(drv);
  if (std::isnan(result)) throw NumericalError("impact_restitution: the scaled impact did not end");
  return result;
}

namespace {
struct Target {
  double e;
  bool clipped;
};
double residual(double beta, void* params) {
  const Target& t = *static_cast<const Target*>(params);
  return impact_restitution(beta, t.clipped) - t.e;
}
}  // namespace

double calibrated_beta(double e, bool clipped) {
  const double b0 = restitution_beta(e);
  if (!clipped || e == 1) return b0;
  // Clipping raises e, so more damping is needed: bracket below b0.
  Target tg{e, clipped};
  double hi = b0, lo = 2 * b0 - 0.1;
  int expand = 0;
  while (residual(lo, &tg) > 0) {
    hi = lo;
    lo *= 2;
    if (++expand > 8)
      throw InputError(
          "restitution",
          "e = " + std::to_string(e) + " cannot be reached with the normal force clipped",
          "use tensile = \"kept\" or a larger restitution");
  }
  gsl_function f{residual, &tg};
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(s, &f, lo, hi);
  double beta = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    gsl_root_fsolver_iterate(s);
    beta = gsl_root_fsolver_root(s);
    const double a = gsl_root_fsolver_x_lower(s), b = gsl_root_fsolver_x_upper(s);
    if (gsl_root_test_interval(a, b, 1e-13, 1e-12) == GSL_SUCCESS) break;
  }
  gsl_root_fsolver_free(s);
  return beta;
}

}  // namespace bedshear
