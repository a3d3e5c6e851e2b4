#pragma once
// Keeps the void fraction at or above alpha_min without losing solid volume. CFDEM clamps alpha
// and drops the excess volume (its `tooMuch`); here the excess of an over-full cell moves to its
// face neighbours instead: first into their free room (shared fairly between donors), and what
// does not fit is passed on equally and moves further on the next sweep. The sweeps are planned
// on the cell field alone (O(cells) each); then each grain's weights are mapped once through
// where its cells' solid ended (a grain's share in an over-full cell moves in the same
// proportion), so the drag exchange and the sampling keep using exactly the weights that define
// alpha, every grain's weights still sum to 1, and the work and memory stay linear in grains and
// cells whatever the number of sweeps.
#include <vector>

#include "coupling/GrainWeights.hpp"
#include "grains/GrainSet.hpp"
#include "mesh/Grid.hpp"

namespace bedshear {

struct BoundReport {
  int sweeps = 0;              // sweeps that moved volume
  double moved = 0;            // solid volume moved, m^3 (summed over sweeps)
  std::size_t entries_in = 0;  // (grain, cell) weights of the kernel
  std::size_t entries = 0;     // after the bound
};

// Throws NumericalError when the grains hold more than (1 - alpha_min) of the whole grid.
// `scratch` (any content) keeps its memory for the next call: the time loop calls this every
// fluid step, and fresh weight arrays of a 10 000-grain bed cost page faults each time. `solid`
// returns the solid volume per cell of the weights as they return (solid_volume), which the
// bound has at hand when it moves nothing.
BoundReport bound_void_fraction(const Grid& grid, const GrainSet& g,
                                const std::vector<double>& cell_volume, double alpha_min,
                                GrainWeights& w, GrainWeights& scratch, std::vector<double>& solid);
BoundReport bound_void_fraction(const Grid& grid, const GrainSet& g,
                                const std::vector<double>& cell_volume, double alpha_min,
                                GrainWeights& w);

// Solid volume per cell, sum_i w_ic V_i, m^3.
std::vector<double> solid_volume(const GrainSet& g, const GrainWeights& w, std::size_t cells);

}  // namespace bedshear
