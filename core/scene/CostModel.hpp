#pragma once
// The cost of a run before it starts, from its size: what `bedshear run` prints first and what
// `bedshear estimate` gives a workflow to ask a cluster for (docs/campaigns.md, "The cost model").
//
//   wall = n_dem N (c_grain + [liquid] c_liquid_grain) + n_fluid (M c_cell + N c_coupled_grain)
//   peak memory = b_base + N b_grain + M b_cell
//
// N grains, M fluid cells (0 without [effects.fluid]), n_dem DEM steps, n_fluid = n_dem /
// coupling_interval fluid steps. c_grain is the grain side (integrator, contacts, walls, gravity)
// per grain-step; c_liquid_grain the liquid-side forces (drag, pressure gradient, viscous force,
// virtual mass) applied at every DEM step, per grain; c_cell the liquid's own step per cell;
// c_coupled_grain the exchange (void fraction, fluid samples, forces) per grain and fluid step.
// The constants are measured on one machine by bench/cost/calibrate.sh; a settled, sheared bed
// of glass spheres is what they describe (a dilute or a very dense bed costs less or more per
// grain-step).
#include <cstddef>
#include <string>

#include "scene/Scene.hpp"

namespace bedshear {

struct CostConstants {
  double grain_step = 1.3e-7;          // c_grain, s per grain and DEM step
  double liquid_grain_step = 3.5e-8;   // c_liquid_grain, s per grain and DEM step
  double cell_step = 4.0e-6;           // c_cell, s per cell and fluid step
  double coupled_grain_step = 3.0e-6;  // c_coupled_grain, s per grain and fluid step
  double base_bytes = 3.0e7;           // b_base: the executable, libraries, HDF5 buffers
  double grain_bytes = 1.1e3;          // b_grain: grain arrays, contact list and histories
  double cell_bytes = 4.2e3;           // b_cell: fields, solver vectors and factorisations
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
