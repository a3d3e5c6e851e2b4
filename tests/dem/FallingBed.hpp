#pragma once
// A small bed falling and sliding in a box periodic along x: many contacts forming, sliding and
// breaking, for the contact effects' tests.
#include <cstdint>

#include "dem/DemSimulation.hpp"
#include "tests/dem/RandomGrains.hpp"

namespace bedshear::test {

inline Material glass(double e = 0.5) {
  Material m;
  m.restitution = e;
  return m;
}

inline Domain open_box() {
  Domain d;
  d.lo = {0, 0, 0};
  d.hi = {0.02, 0.02, 0.02};
  d.periodic[0] = true;
  d.periodic[1] = d.periodic[2] = false;
  d.lid = false;
  return d;
}

// A small bed falling and sliding: many contacts forming, sliding and breaking.
inline System falling_bed(std::uint64_t seed = 3) {
  Domain d = open_box();
  d.hi = {0.012, 0.012, 0.02};
  System s = single_material_system(glass(0.3), d, 2e-6);
  s.grains = random_grains(d, 120, 2e-3, 1e-4, 2e-4, seed);
  for (std::size_t i = 0; i < s.grains.size(); ++i) s.grains.velocity[i] = {0.3, 0, 0};
  return s;
}

}  // namespace bedshear::test
