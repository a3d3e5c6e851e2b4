#pragma once
// State shared by the coupling effects of one System: the kernel (installed by the void-fraction
// effect; without it, all of a grain sits in the cell of its centre), the grain-to-cell weights
// for the current grain positions. It lives in System::coupling, so effects need no knowledge of
// each other.
#include <cstdint>
#include <memory>
#include <vector>

#include "coupling/BoundVoidFraction.hpp"
#include "coupling/GrainWeights.hpp"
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
  GrainWeights bound_scratch;   // the bound's working copy, kept for its memory
  BoundReport bound_report;     // of the last weights (sweeps, volume moved, entries)
  long long weights_step = -1;  // DEM step the weights belong to
  // The grains' ids in the order the weights list them: a new order (Simulation::reorder) or
  // other grains make them stale even within the same step.
  std::vector<std::int64_t> weights_ids;
  std::vector<double> cell_volume;  // of the fluid grid, cached
  // The drag's return-flow answer for the pressure-gradient force (Drag, return_flow =
  // "implicit"): per grain K (1 - alpha)/alpha^2, N s/m, and the velocity the liquid saw, m/s.
  // Written in add_exchange, read in cells_to_grains of the same fluid step; empty when lagged.
  std::vector<double> return_flow_k;
  std::vector<Vec3> return_flow_vref;
  // The return flow's drag on the grain, K (1 - alpha)/alpha, N s/m: along z the liquid is
  // given it back (PressureGradientForce), so the walls hold all of that answer.
  std::vector<double> return_flow_liquid_k;
};

// The coupling state of `sys`, created on first use.
CouplingState& coupling_state(System& sys);

// The weights for the grains' current positions (recomputed once per DEM step). Requires a fluid.
const GrainWeights& grain_weights(System& sys);

// Cell volumes of the fluid grid.
const std::vector<double>& cell_volumes(System& sys);

}  // namespace bedshear
