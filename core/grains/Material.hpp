#pragma once
// A grain (or wall) material and the species that use it.
#include <string>
#include <vector>

namespace bedshear {

struct Material {
  std::string name;
  double density = 2500;           // kg/m^3
  double youngs_modulus = 0.46e9;  // Pa
  double poisson_ratio = 0.245;
  double restitution = 0.051;     // normal coefficient of restitution
  double friction = 0.6;          // Coulomb sliding friction
  double rolling_friction = 0.0;  // rolling resistance coefficient
};

// A species groups grains for analysis and colour (e.g. "large", "small").
struct Species {
  std::string name;
  int material = 0;  // index into System::materials
};

// Index of `name` in `list` (by .name), or -1.
template <class T>
int index_of(const std::vector<T>& list, const std::string& name) {
  for (std::size_t i = 0; i < list.size(); ++i)
    if (list[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace bedshear
