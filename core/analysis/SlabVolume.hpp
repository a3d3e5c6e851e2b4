#pragma once
// The volume of a sphere inside a horizontal slab, from the spherical cap: the part of a sphere
// of radius r below a plane at height h above its lowest point has
//   V_cap(h) = pi h^2 (3 r - h) / 3,   0 <= h <= 2 r
// (e.g. Beyer, CRC Standard Mathematical Tables, "spherical segment"). What makes the solid
// fraction phi(z) exact rather than a count of centres.
#include <algorithm>
#include <numbers>

namespace bedshear::analysis {

// Volume of a sphere of radius r below the plane `h` above its lowest point (0 below it, the
// whole sphere above 2 r).
inline double sphere_cap_volume(double r, double h) {
  h = std::clamp(h, 0.0, 2 * r);
  return std::numbers::pi * h * h * (3 * r - h) / 3;
}

// Volume of the sphere of centre height zc and radius r between the planes z0 < z1.
inline double sphere_slab_volume(double zc, double r, double z0, double z1) {
  const double bottom = zc - r;
  return sphere_cap_volume(r, z1 - bottom) - sphere_cap_volume(r, z0 - bottom);
}

}  // namespace bedshear::analysis
