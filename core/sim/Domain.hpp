#pragma once
// The box: x streamwise, y spanwise, z vertical. Periodic sides have no wall; the others are
// planes. The lid (top wall, z = hi.z) moves in +x with a prescribed velocity schedule.
#include <cmath>
#include <string>
#include <vector>

#include "common/Vec3.hpp"

namespace bedshear {

// Lid velocity in x as a function of time: rows (t, U) with step or linear interpolation.
struct LidSchedule {
  std::vector<double> t;  // s, increasing
  std::vector<double> u;  // m/s
  bool linear = false;    // false: U holds from its time until the next row

  double velocity(double time) const;
};

struct Domain {
  Vec3 lo{0, 0, 0};
  Vec3 hi{0.1, 0.04, 0.03};
  bool periodic[3] = {true, false, false};
  bool lid = true;  // the top is a moving wall (else a fixed wall), when z is not periodic
  LidSchedule lid_schedule;

  Vec3 size() const { return hi - lo; }
  // Wraps a position into the box along periodic axes (inline: the integrator calls it once per
  // grain and step).
  Vec3 wrap(Vec3 x) const {
    for (int a = 0; a < 3; ++a) {
      if (!periodic[a]) continue;
      const double L = hi[a] - lo[a];
      double& c = x[a];
      if (c < lo[a] || c >= hi[a]) {
        c -= L * std::floor((c - lo[a]) / L);
        if (c >= hi[a]) c -= L;  // guards the round-off case c == hi
      }
    }
    return x;
  }
  // Shortest separation a - b under the periodic axes (minimum image).
  Vec3 separation(const Vec3& a, const Vec3& b) const;
};

}  // namespace bedshear
