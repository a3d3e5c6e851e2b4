#pragma once
// Vec3 arrays to and from flat doubles, for checkpoints.
#include <vector>

#include "common/Vec3.hpp"

namespace bedshear {

inline std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> o;
  o.reserve(3 * v.size());
  for (const Vec3& x : v) o.insert(o.end(), {x.x, x.y, x.z});
  return o;
}

inline std::vector<Vec3> unflatten(const std::vector<double>& d) {
  std::vector<Vec3> o(d.size() / 3);
  for (std::size_t i = 0; i < o.size(); ++i) o[i] = {d[3 * i], d[3 * i + 1], d[3 * i + 2]};
  return o;
}

}  // namespace bedshear
