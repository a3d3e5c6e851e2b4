#pragma once
// Where a run's wall time goes, by phase and by effect (Simulation::set_profiling). `bedshear run`
// prints it at the end; the coupled benchmark reads it. The grain side is the integrator and the
// forces of the effects with no fluid phase (contacts, walls, gravity); the liquid side is every
// fluid phase plus the per-DEM-step forces of the effects that have one (drag, pressure gradient,
// viscous force, virtual mass).
#include <string>
#include <vector>

namespace bedshear {

struct CostProfile {
  struct Entry {
    std::string effect;
    bool liquid_side = false;  // Effect::liquid_side
    // s: grains_to_cells + add_exchange, advance_fluid + fluid_advanced, cells_to_grains,
    // add_grain_forces + grain_forces_added
    double to_cells = 0, fluid = 0, to_grains = 0, grain_forces = 0;
    double fluid_phases() const { return to_cells + fluid + to_grains; }
  };
  std::vector<Entry> effects;  // in the simulation's effect order
  double integrator = 0;       // velocity Verlet halves, s
  double reorder = 0;          // putting the grains in a new order (Simulation), s
  long long fluid_steps = 0, dem_steps = 0;

  double grain_side() const {
    double s = integrator + reorder;
    for (const auto& e : effects)
      if (!e.liquid_side) s += e.grain_forces;
    return s;
  }
  double liquid_side() const {
    double s = 0;
    for (const auto& e : effects) s += e.fluid_phases() + (e.liquid_side ? e.grain_forces : 0.0);
    return s;
  }
};

}  // namespace bedshear
