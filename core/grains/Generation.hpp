#pragma once
// Grain batches as a scene describes them, and the generator that turns them into grains.
#include <cstdint>
#include <string>
#include <vector>

#include "common/Vec3.hpp"
#include "grains/GrainSet.hpp"

namespace bedshear {

// One [[grains]] table of a scene: either explicit grains or a generated population.
struct GrainBatch {
  std::string species;
  double density = 2500;  // of the species' material, kg/m^3

  // Grains of this species taken from a snapshot file of an earlier run (e.g. a bed settled in
  // a taller box), positions, velocities and diameters as stored; used when not empty.
  std::string from_snapshot;

  // Explicit grains (used when `positions` is not empty).
  std::vector<Vec3> positions;
  std::vector<double> diameters;
  std::vector<Vec3> velocities;  // empty: at rest
  std::vector<Vec3> omegas;      // angular velocities; empty: not spinning
  std::vector<int> fixed_each;   // per explicit grain, 1: held in place; empty: as `motion`

  // Generated grains: Gaussian diameters truncated at mean ± cut, placed at random without
  // overlap inside [region_lo, region_hi]. Either `count` or `solid_volume` sets how many.
  long long count = 0;
  double solid_volume = 0;  // m^3; count = the number whose expected volume sums to this
  double diameter_mean = 0, diameter_std = 0, diameter_cut = 0;  // m
  Vec3 region_lo, region_hi;
  std::uint64_t seed = 1;

  // How every grain of the batch moves (GrainSet::fixed): free, held in place, or at its given
  // velocity and angular velocity whatever the forces.
  std::uint8_t motion = GrainSet::kFree;
};

// Appends the batch's grains to `grains` (ids continue from the largest present). Generated
// grains do not overlap each other nor any grain already present (periodic images included when
// `periodic` says so). Throws InputError naming `where` when the region cannot hold them.
void generate_batch(const GrainBatch& batch, int species_index, const Vec3& box_lo,
                    const Vec3& box_hi, const bool periodic[3], const std::string& where,
                    GrainSet& grains);

}  // namespace bedshear
