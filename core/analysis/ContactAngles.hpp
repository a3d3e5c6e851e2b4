#pragma once
// Where the contacts of a species' grains sit around them, projected on the x-z plane with the
// paper's convention: the angle of the contact point seen from the grain's centre,
//   theta = atan2(z_contact - z_grain, x_contact - x_grain)   in degrees, (-180, 180]
// 0 deg downstream (+x), 90 deg straight above, -45 deg downstream and below (the point a grain
// pushed downstream rolls over). x separations take the periodic minimum image. Only
// grain-grain contacts count. The histogram keeps counts per z bin of the grain's centre, so
// that layers (creep, bedload thirds) can be chosen once the run's z_c and z_s are known.
#include <vector>

#include "analysis/ContactEnds.hpp"
#include "analysis/ZBins.hpp"
#include "io/Snapshot.hpp"

namespace bedshear::analysis {

double contact_angle_xz(const Vec3& centre, const Vec3& point, double period_x);

class ContactAngles {
 public:
  ContactAngles(ZBins bins, int angle_bins, int species, double period_x);
  void add(const Snapshot& s, const ContactEnds& ends);
  int angle_bins() const { return angles_; }
  double angle_centre(int a) const;  // degrees
  // Counts per angle bin of the grains with their centre in [z0, z1).
  std::vector<double> layer(double z0, double z1) const;

 private:
  ZBins bins_;
  int angles_, species_;
  double period_x_;
  std::vector<double> counts_;  // [z bin][angle bin]
};

}  // namespace bedshear::analysis
