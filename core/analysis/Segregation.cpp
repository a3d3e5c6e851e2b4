#include "analysis/Segregation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bedshear::analysis {

double species_height(const Snapshot& s, int species) {
  double v = 0, vz = 0;
  const auto& g = s.grains;
  for (std::size_t i = 0; i < g.id.size(); ++i) {
    if (g.species[i] != species) continue;
    const double r = g.radius[i], vol = r * r * r;  // the common 4 pi / 3 cancels
    v += vol;
    vz += vol * g.position[i].z;
  }
  return v > 0 ? vz / v : std::numeric_limits<double>::quiet_NaN();
}

double segregation_degree(double separation, double separation0) {
  return 0.5 * (1 - separation / separation0);
}

namespace {

struct Trial {
  double amplitude = 0, residual = 0;
};

Trial amplitude_for(const std::vector<double>& t, const std::vector<double>& a, double tau) {
  double fa = 0, ff = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double f = -std::expm1(-(t[i] - t[0]) / tau);
    fa += f * a[i];
    ff += f * f;
  }
  Trial r;
  r.amplitude = ff > 0 ? fa / ff : 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double e = a[i] + r.amplitude * std::expm1(-(t[i] - t[0]) / tau);
    r.residual += e * e;
  }
  return r;
}

}  // namespace

ExponentialFit fit_saturating_exponential(const std::vector<double>& t,
                                          const std::vector<double>& a) {
  ExponentialFit fit;
  if (t.size() < 3 || t.size() != a.size()) {
    fit.message = "fewer than 3 samples";
    return fit;
  }
  const double span = t.back() - t[0];
  double dt = span;
  for (std::size_t i = 1; i < t.size(); ++i) dt = std::min(dt, t[i] - t[i - 1]);
  if (!(span > 0) || !(dt > 0)) {
    fit.message = "the samples do not span a time";
    return fit;
  }
  double st = 0, ss = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    st += (t[i] - t[0]) * a[i];
    ss += (t[i] - t[0]) * (t[i] - t[0]);
  }
  fit.initial_slope = st / ss;
  // Scan log tau from a tenth of the shortest interval to a hundred times the span.
  const double lo = std::log(0.1 * dt), hi = std::log(100 * span);
  const int scan = 400;
  int best = 0;
  double least = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= scan; ++k) {
    const double r = amplitude_for(t, a, std::exp(lo + (hi - lo) * k / scan)).residual;
    if (r < least) {
      least = r;
      best = k;
    }
  }
  double x0 = lo + (hi - lo) * std::max(0, best - 1) / scan;
  double x1 = lo + (hi - lo) * std::min(scan, best + 1) / scan;
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  for (int it = 0; it < 200 && x1 - x0 > 1e-12; ++it) {
    const double p = x1 - g * (x1 - x0), q = x0 + g * (x1 - x0);
    if (amplitude_for(t, a, std::exp(p)).residual <= amplitude_for(t, a, std::exp(q)).residual)
      x1 = q;
    else
      x0 = p;
  }
  const double tau = std::exp(0.5 * (x0 + x1));
  const Trial r = amplitude_for(t, a, tau);
  if (!(r.amplitude != 0)) {
    fit.message = "no rise to fit";
    return fit;
  }
  // Within one scan interval of either end: the residual still falls towards the bound.
  const double step = (hi - lo) / scan;
  if (x1 > hi - step) {
    fit.message = fmt::format(
        "alpha(t) has not begun to saturate: the best tau is the fit's bound, 100 times the "
        "window, so A and tau are not measured apart, only the initial slope ({:.4g} 1/s)",
        fit.initial_slope);
    return fit;
  }
  if (x0 < lo + step) {
    fit.message = "alpha(t) jumps within the first interval: tau is below the sampling";
    return fit;
  }
  // Jacobian columns d/dA and d/dtau of A (1 - exp(-s/tau)).
  double jaa = 0, jat = 0, jtt = 0;
  for (double ti : t) {
    const double s = ti - t[0], e = std::exp(-s / tau);
    const double da = 1 - e, dtau = -r.amplitude * s / (tau * tau) * e;
    jaa += da * da;
    jat += da * dtau;
    jtt += dtau * dtau;
  }
  const double n = static_cast<double>(t.size());
  const double s2 = r.residual / std::max(1.0, n - 2), det = jaa * jtt - jat * jat;
  fit.ok = true;
  fit.amplitude = r.amplitude;
  fit.time_constant = tau;
  fit.amplitude_error = det > 0 ? std::sqrt(s2 * jtt / det) : 0;
  fit.time_constant_error = det > 0 ? std::sqrt(s2 * jaa / det) : 0;
  fit.rms = std::sqrt(r.residual / n);
  return fit;
}

}  // namespace bedshear::analysis
