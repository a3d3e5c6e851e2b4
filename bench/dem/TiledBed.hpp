#pragma once
// Beds of any size for the DEM scaling benchmark: one tile of 1 000 grains (150 of 3 mm below
// 850 of 2 mm, the reduced case's glass), generated at random places in a 30 x 30 mm box periodic
// along x and y, settled under gravity and, for the sheared state, dragged at the top
// (TopDrag, BedFromDump.hpp); then k x k copies side by side: periodic along x and y, the copies
// join without a seam. The copies' grains are numbered in a shuffled order (fixed seed), as
// grains generated at random places over the whole bed would be.
#include <cstdint>

#include "grains/GrainSet.hpp"

#include "sim/System.hpp"

namespace bedshear::bench {

// The tile after `steps` steps of dt = 1e-6 s under gravity.
System settled_tile(long long steps);

// A copy of `tile` after `steps` steps of top drag on the grains above z_c (TopDrag).
System sheared_tile(const System& tile, long long steps, double z_c);

// k x k copies of `tile`, ids shuffled with `seed`.
System tiled_bed(const System& tile, int k, std::uint64_t seed);

}  // namespace bedshear::bench
