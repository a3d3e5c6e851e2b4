#include "sim/Domain.hpp"

#include <cmath>

namespace bedshear {

double LidSchedule::velocity(double time) const {
  if (t.empty()) return 0.0;
  if (time <= t.front()) return u.front();
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (time < t[k]) {
      if (!linear) return u[k - 1];
      const double s = (time - t[k - 1]) / (t[k] - t[k - 1]);
      return u[k - 1] + s * (u[k] - u[k - 1]);
    }
  }
  return u.back();
}

Vec3 Domain::separation(const Vec3& a, const Vec3& b) const {
  Vec3 d = a - b;
  for (int k = 0; k < 3; ++k) {
    if (!periodic[k]) continue;
    const double L = hi[k] - lo[k];
    if (d[k] > 0.5 * L)
      d[k] -= L;
    else if (d[k] < -0.5 * L)
      d[k] += L;
  }
  return d;
}

}  // namespace bedshear
