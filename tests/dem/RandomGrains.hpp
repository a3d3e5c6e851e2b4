#pragma once
// Grains of one species generated at random places filling the box `d` (Generation.hpp).
#include "grains/Generation.hpp"
#include "sim/Domain.hpp"

namespace bedshear::test {

// Gaussian diameters (mean, sd) truncated at mean +- cut.
inline GrainSet random_grains(const Domain& d, long long n, double diameter, double sd, double cut,
                              std::uint64_t seed) {
  GrainBatch b;
  b.count = n;
  b.diameter_mean = diameter;
  b.diameter_std = sd;
  b.diameter_cut = cut;
  b.region_lo = d.lo;
  b.region_hi = d.hi;
  b.seed = seed;
  GrainSet g;
  generate_batch(b, 0, d.lo, d.hi, d.periodic, "g", g);
  return g;
}

}  // namespace bedshear::test
