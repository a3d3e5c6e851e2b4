#pragma once
// State shared by the coupling effects of one System: the kernel (installed by the void-fraction
// effect; without it, all of a grain sits in the cell of its centre), the grain-to-cell weights
// for the current grain positions. It lives in System::coupling, so effects need no knowledge of
// each other.
#include <cstdint>
#include <memory>
#include <vector>

#include "coupling/BoundVoidFraction.hpp"
#include "coupling/GrainSamples.hpp"
#include "coupling/GrainWeights.hpp"
#include "coupling/ReturnFlow.hpp"
#include "coupling/VoidFractionKernel.hpp"
#include "sim/System.hpp"

namespace bedshear {

// The void fraction of the densest packing of equal spheres, 1 - pi/(3 sqrt 2) (Kepler): a kernel
// reports less only where cells are smaller than a grain.
inline constexpr double kDensestPackingAlpha = 0.2595;

struct CouplingState {
  std::unique_ptr<VoidFractionKernel> kernel;  // null: centre cell
  double alpha_min = 0.0;                      // bound on the void fraction (0: no bound)
  bool bound = false;                          // the kernel comes with a bound (void_fraction)
  GrainWeights weights;
  GrainWeights bound_scratch;         // the bound's working copy, kept for its memory
  BoundReport bound_report;           // of the last weights (sweeps, volume moved, entries)
  long long weights_step = -1;        // DEM step the weights belong to
  std::uint64_t weights_version = 0;  // counts the weights computed, for what is derived from them
  // The grains' ids in the order the weights list them: a new order (Simulation::reorder) or
  // other grains make them stale even within the same step.
  std::vector<std::int64_t> weights_ids;
  std::vector<double> cell_volume;          // of the fluid grid, cached
  std::vector<double> cell_inverse_volume;  // 1 / cell_volume, cached with it
  std::vector<double> solid;        // solid volume per cell of the weights, see solid_in_cells
  std::uint64_t solid_version = 0;  // the weights_version `solid` belongs to
  GrainSamples samples;             // fluid fields at the grains, see fluid_at_grains
  // The drag's implicit return flow (null without a drag), and whether a pressure-gradient force
  // takes the pressure part of its answer (set when that force is built).
  std::shared_ptr<ReturnFlow> return_flow;
  bool return_flow_pressure = false;
};

// The coupling state of `sys`, created on first use.
CouplingState& coupling_state(System& sys);

// The weights for the grains' current positions (recomputed once per DEM step). Requires a fluid.
const GrainWeights& grain_weights(System& sys);

// Cell volumes of the fluid grid, and their inverses.
const std::vector<double>& cell_volumes(System& sys);
const std::vector<double>& cell_inverse_volumes(System& sys);

// Solid volume per cell of the current weights (solid_volume), m^3: the bound's own when it
// ran for these weights.
const std::vector<double>& solid_in_cells(System& sys);

// The fluid's field sys.fluid->*field sampled at every grain with the current weights; the
// fields the effects ask for are sampled together (GrainSamples).
const std::vector<Vec3>& fluid_at_grains(System& sys, GrainSamples::Field field);

}  // namespace bedshear
