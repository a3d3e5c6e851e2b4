#pragma once
// The names of the wall planes in the walls effect's order (x, y, z; low side first), for the
// probes' columns: x_low, x_high, y_low, y_high, floor, lid.
#include <string>
#include <vector>

#include "sim/Domain.hpp"

namespace bedshear {

inline std::vector<std::string> wall_names(const Domain& d) {
  std::vector<std::string> names;
  const char* axis = "xyz";
  for (int a = 0; a < 3; ++a) {
    if (d.periodic[a]) continue;
    names.push_back(a == 2 ? "floor" : std::string(1, axis[a]) + "_low");
    names.push_back(a == 2 ? "lid" : std::string(1, axis[a]) + "_high");
  }
  return names;
}

}  // namespace bedshear
