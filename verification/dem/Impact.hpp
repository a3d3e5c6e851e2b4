#pragma once
// Binary impacts run through the real contacts/walls effects and the time loop, measured the way
// the Hertz references define them: peak overlap and force, contact time (start and end located
// by linear interpolation of the overlap between steps), normal and tangential restitution, spin.
#include <string>

#include "grains/Material.hpp"

namespace bedshear::verify {

struct ImpactSetup {
  bool wall = false;  // sphere-wall (plane z = 0) instead of two equal spheres head-on
  std::string wall_convention = "half_space";
  std::string tensile = "kept";
  Material material;
  double diameter = 3e-3;  // m
  double speed = 0.1;      // m/s: normal approach speed (relative speed for two spheres)
  double tangential = 0;   // m/s: tangential speed of the sphere at impact (wall only)
  double dt = 1e-6;        // s
  double gap = 2e-6;       // m: initial surface gap
};

struct ImpactResult {
  double overlap_max = 0;   // m
  double force_max = 0;     // N
  double contact_time = 0;  // s
  double e_normal = 0;      // rebound / approach normal speed
  double e_tangential = 0;  // rebound / approach tangential speed of the centre
  double spin = 0;          // rad/s after the impact (about y, positive for +x sliding)
  double energy_max = 0;    // J: largest kinetic + elastic energy seen (stability checks)
  double energy_in = 0;     // J
  long long steps = 0;
  double wall_seconds = 0;
};

ImpactResult run_impact(const ImpactSetup& s);

// Hertz theory for the same setup (E* by the wall convention): peak overlap, force, contact time.
struct HertzReference {
  double E_star, r_eff, m_eff;
  double overlap_max, force_max, contact_time;
};
HertzReference hertz_reference(const ImpactSetup& s);

}  // namespace bedshear::verify
