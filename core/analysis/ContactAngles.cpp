#include "analysis/ContactAngles.hpp"

#include <cmath>
#include <numbers>

namespace bedshear::analysis {

double contact_angle_xz(const Vec3& centre, const Vec3& point, double period_x) {
  double dx = point.x - centre.x;
  if (period_x > 0) dx -= period_x * std::round(dx / period_x);
  return std::atan2(point.z - centre.z, dx) * 180 / std::numbers::pi;
}

ContactAngles::ContactAngles(ZBins bins, int angle_bins, int species, double period_x)
    : bins_(bins),
      angles_(angle_bins),
      species_(species),
      period_x_(period_x),
      counts_(static_cast<std::size_t>(bins.count) * static_cast<std::size_t>(angle_bins), 0.0) {}

double ContactAngles::angle_centre(int a) const {
  return -180 + (a + 0.5) * 360.0 / angles_;
}

void ContactAngles::add(const Snapshot& s, const ContactEnds& ends) {
  const auto& g = s.grains;
  auto count = [&](int row, const Vec3& point) {
    const auto r = static_cast<std::size_t>(row);
    if (g.species[r] != species_) return;
    const int k = bins_.index(g.position[r].z);
    if (k < 0) return;
    const double theta = contact_angle_xz(g.position[r], point, period_x_);
    int a = static_cast<int>(std::floor((theta + 180) / 360 * angles_));
    a = (a % angles_ + angles_) % angles_;  // theta = 180 lands in the first bin
    counts_[static_cast<std::size_t>(k) * static_cast<std::size_t>(angles_) +
            static_cast<std::size_t>(a)] += 1;
  };
  for (std::size_t m = 0; m < ends.row_i.size(); ++m) {
    if (ends.row_j[m] < 0) continue;
    count(ends.row_i[m], s.contacts.point[m]);
    count(ends.row_j[m], s.contacts.point[m]);
  }
}

std::vector<double> ContactAngles::layer(double z0, double z1) const {
  std::vector<double> out(static_cast<std::size_t>(angles_), 0.0);
  for (int k = 0; k < bins_.count; ++k) {
    const double zc = bins_.centre(k);
    if (zc < z0 || zc >= z1) continue;
    for (int a = 0; a < angles_; ++a)
      out[static_cast<std::size_t>(a)] +=
          counts_[static_cast<std::size_t>(k) * static_cast<std::size_t>(angles_) +
                  static_cast<std::size_t>(a)];
  }
  return out;
}

}  // namespace bedshear::analysis
