#pragma once
// A DEM run built directly in C++ (no scene file): the contacts effect, optionally walls and
// gravity, with the schema defaults except the options given. Used by verification cases, tests
// and benchmarks.
#include <string>

#include "common/Vec3.hpp"
#include "sim/TimeLoop.hpp"

namespace bedshear {

struct DemOptions {
  std::string tensile = "kept";  // contacts.tensile and walls.tensile
  bool walls = true;
  std::string wall_convention = "half_space";  // walls.convention
  bool gravity = false;
  Vec3 g{0, 0, -9.81};
  double skin = 2e-4;
  double max_impact_speed = 1.0;
};

// Effects in order: gravity (if on), contacts, walls (if on).
Simulation make_dem_simulation(System sys, const DemOptions& opt = {});

// One material and one species named "grains" (index 0).
System single_material_system(const Material& m, const Domain& d, double dt);

}  // namespace bedshear
