#pragma once
// A DEM run built directly in C++ (no scene file): the contacts effect, optionally walls and
// gravity, with the schemas' defaults except the options given (an option left unset is the
// schema's default, so no default is written twice). Used by verification cases, tests and
// benchmarks.
#include <map>
#include <optional>
#include <string>

#include "common/Vec3.hpp"
#include "sim/Simulation.hpp"

namespace bedshear {

struct DemOptions {
  bool walls = true;
  bool gravity = false;
  std::optional<std::string> tensile;          // contacts.tensile and walls.tensile
  std::optional<std::string> wall_convention;  // walls.convention
  std::optional<Vec3> g;                       // gravity.g
  std::optional<double> skin;                  // contacts.skin
  std::optional<double> wall_skin;             // walls.skin
  std::optional<double> max_impact_speed;      // contacts and walls.max_impact_speed
};

// Effects in order: gravity (if on), contacts, walls (if on).
Simulation make_dem_simulation(System sys, const DemOptions& opt = {});

// One material and one species named "grains" (index 0).
System single_material_system(const Material& m, const Domain& d, double dt);

}  // namespace bedshear
