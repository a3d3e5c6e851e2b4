#pragma once
// A small bed falling and sliding in a box periodic along x: many contacts forming, sliding and
// breaking, for the contact effects' tests.
#include <cstdint>

#include "dem/DemSimulation.hpp"
#include "grains/Generation.hpp"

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
  GrainBatch b;
  b.count = 120;
  b.diameter_mean = 2e-3;
  b.diameter_std = 1e-4;
  b.diameter_cut = 2e-4;
  b.region_lo = {0, 0, 0};
  b.region_hi = {0.012, 0.012, 0.02};
  b.seed = seed;
  generate_batch(b, 0, s.domain.lo, s.domain.hi, s.domain.periodic, "g", s.grains);
  for (std::size_t i = 0; i < s.grains.size(); ++i) s.grains.velocity[i] = {0.3, 0, 0};
  return s;
}

}  // namespace bedshear::test
