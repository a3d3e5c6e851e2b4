#pragma once
// Beds of any size for the DEM scaling benchmark: one tile of 1 000 grains (150 of 3 mm below
// 850 of 2 mm, the reduced case's glass), generated at random places in a 30 x 30 mm box periodic
// along x and y, settled under gravity and, for the sheared state, dragged at the top
// (TopDrag, BedFromDump.hpp); then k x k copies side by side: periodic along x and y, the copies
// join without a seam. The copies' grains are numbered in a shuffled order (fixed seed), as
// grains generated at random places over the whole bed would be.
#include <cstdint>

#include "sim/System.hpp"

namespace bedshear::bench {

struct TileRun {
  long long settle_steps = 150000;  // dt = 1e-6 s: the grains land and come to rest
  long long shear_steps = 0;        // then top drag for this many steps (0: settled)
  double z_c = 0.007;               // drag on grains above this height, m
};

// The tile after its settling (and shearing) run.
System settled_tile(const TileRun& run);

// k x k copies of `tile`, ids shuffled with `seed`.
System tiled_bed(const System& tile, int k, std::uint64_t seed);

}  // namespace bedshear::bench
