#include "analysis/BedLevels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bedshear::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Least-squares line y = a + b x through the points; the squared residual.
struct Line {
  double a = 0, b = 0, residual = 0;
};
Line fit_line(const std::vector<double>& x, const std::vector<double>& y, std::size_t from,
              std::size_t to) {
  const auto n = static_cast<double>(to - from);
  double sx = 0, sy = 0;
  for (std::size_t i = from; i < to; ++i) {
    sx += x[i];
    sy += y[i];
  }
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = from; i < to; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  Line l;
  l.b = sxy / sxx;
  l.a = my - l.b * mx;
  for (std::size_t i = from; i < to; ++i) {
    const double r = y[i] - (l.a + l.b * x[i]);
    l.residual += r * r;
  }
  return l;
}

}  // namespace

double saturated_fraction(const std::vector<double>& phi, int window) {
  const auto w = static_cast<std::size_t>(std::max(1, window));
  double best = kNaN;
  for (std::size_t k = 0; k + w <= phi.size(); ++k) {
    double s = 0;
    for (std::size_t i = k; i < k + w; ++i) s += phi[i];
    if (std::isfinite(s) && !(s / static_cast<double>(w) <= best))
      best = s / static_cast<double>(w);
  }
  return best;
}

double surface_height(const ZBins& bins, const std::vector<double>& phi, double phi_sat) {
  const double half = 0.5 * phi_sat;
  if (!std::isfinite(half) || !(half > 0)) return kNaN;
  for (std::size_t k = phi.size(); k-- > 1;) {
    const double lo = phi[k - 1], hi = phi[k];
    if (lo >= half && hi < half) {
      const double z0 = bins.centre(static_cast<int>(k - 1));
      return z0 + bins.width * (lo - half) / (lo - hi);
    }
  }
  return kNaN;
}

Kink kink_height(const ZBins& bins, const std::vector<double>& vx, double z_lo, double z_hi,
                 int min_points) {
  std::vector<double> z, y;
  for (std::size_t k = 0; k < vx.size(); ++k) {
    const double zc = bins.centre(static_cast<int>(k));
    if (zc < z_lo || zc > z_hi || !(vx[k] > 0) || !std::isfinite(vx[k])) continue;
    z.push_back(zc);
    y.push_back(std::log(vx[k]));
  }
  Kink best{kNaN, kNaN, kNaN};
  const auto m = static_cast<std::size_t>(std::max(2, min_points));
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t split = m; split + m <= z.size(); ++split) {
    const Line below = fit_line(z, y, 0, split), above = fit_line(z, y, split, z.size());
    const double r = below.residual + above.residual;
    if (!(r < least) || below.b == above.b) continue;
    least = r;
    const double zc = (below.a - above.a) / (above.b - below.b);
    best = {std::clamp(zc, z[split - 1], z[split]), below.b, above.b};
  }
  return best;
}

double departure_height(const ZBins& bins, const std::vector<double>& f, double z_lo, double z_hi,
                        double threshold) {
  double sum = 0;
  int n = 0;
  std::size_t top = 0;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double zc = bins.centre(static_cast<int>(k));
    if (zc < z_lo || zc > z_hi || !std::isfinite(f[k])) continue;
    sum += f[k];
    ++n;
    top = k;
  }
  if (n == 0) return kNaN;
  const double ref = sum / n, limit = threshold * std::abs(ref);
  for (std::size_t k = top + 1; k < f.size(); ++k) {
    if (!std::isfinite(f[k]) || std::abs(f[k] - ref) < limit) continue;
    const double d1 = std::abs(f[k] - ref);
    const double d0 = std::isfinite(f[k - 1]) ? std::abs(f[k - 1] - ref) : 0.0;
    const double z1 = bins.centre(static_cast<int>(k));
    // Between the two bin centres where the departure crosses the limit; when the creep
    // range's own top bin already departs by the limit, at that bin (never below it).
    return z1 - bins.width * (d0 < limit ? (d1 - limit) / (d1 - d0) : 1.0);
  }
  return kNaN;
}

}  // namespace bedshear::analysis
