#pragma once
// The cost of a run before it starts, from its size: what `bedshear run` prints first and what
// `bedshear estimate` gives a workflow to ask a cluster for (docs/campaigns.md, "The cost model").
//
//   wall = n_dem N c_grain + n_fluid (M c_cell + N c_coupled_grain)
//   peak memory = b_base + N b_grain + M b_cell + N b_coupled_grain (the last with a liquid)
//
// N grains, M fluid cells (0 without [effects.fluid]), n_dem DEM steps, n_fluid = n_dem /
// coupling_interval fluid steps (0 without liquid). c_grain is the grain side (integrator,
// contacts, walls, gravity) per grain-step; c_cell the liquid's own step per cell; c_coupled_grain
// the rest of a fluid step per grain: the exchange (void fraction, fluid samples) and the
// liquid-side forces of the DEM steps it covers (measured at coupling_interval 50: per DEM step
// they are within the calibration's noise). CPU time: the constants are for a core of one's own,
// measured by bench/cost/calibrate.py on a settled bed of glass spheres with cells about a grain
// wide (a loose bed costs less per grain-step, cells finer than a grain more per cell).
#include <cstddef>
#include <string>

#include "scene/Scene.hpp"

namespace bedshear {

struct CostConstants {
  double grain_step = 8.7e-8;           // c_grain, s per grain and DEM step
  double cell_step = 1.2e-6;            // c_cell, s per cell and fluid step
  double coupled_grain_step = 1.67e-6;  // c_coupled_grain, s per grain and fluid step
  double base_bytes = 6.94e7;           // b_base: the executable, libraries, HDF5 buffers
  double grain_bytes = 2.11e3;          // b_grain: grain arrays, contact list and histories
  double cell_bytes = 5.23e3;           // b_cell: fields, solver vectors and factorisations
  // b_coupled_grain: a grain's share of the coupling (its kernel weights over the cells it
  // covers, its samples and ledgers), at cells of the paper's size
  double coupled_grain_bytes = 5.51e3;
};

// What a run of a scene has to do from `from_time` to its end_time.
struct RunSize {
  std::size_t grains = 0;
  std::size_t cells = 0;  // 0: no liquid
  double dem_steps = 0;   // doubles: a counted product, never an index
  double fluid_steps = 0;
};

struct CostEstimate {
  RunSize size;
  double grain_seconds = 0;   // the grain side
  double liquid_seconds = 0;  // the liquid and the coupling
  double peak_bytes = 0;
  double wall_seconds() const { return grain_seconds + liquid_seconds; }
};

// The size of `scene` with `grains` grains, run from `from_time` to its end_time (capped by
// [run] max_steps).
RunSize run_size(const Scene& scene, std::size_t grains, double from_time);

CostEstimate estimate_cost(const RunSize& size, const CostConstants& c = {});

// "3h12m", "45s", "12.3 days".
std::string format_duration(double seconds);

}  // namespace bedshear
