#include "fluid/SolverFailure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/Error.hpp"

namespace bedshear {

void report_solver_failure(const System& sys, double fluid_dt, const FluidSettingsNames& settings,
                           const std::string& solver_message) {
  const Grid& grid = sys.fluid->grid;
  double h = std::min(grid.dx(), grid.dy());
  for (int k = 0; k < grid.nz; ++k) h = std::min(h, grid.dz(k));
  double lid = 0;
  if (sys.domain.lid)
    for (double u : sys.domain.lid_schedule.u) lid = std::max(lid, std::fabs(u));
  const double cells_per_step = lid * fluid_dt / h;
  const std::string what = fmt::format(
      "the liquid solver failed in the fluid step from t = {:g} s to {:g} s (DEM step {})",
      sys.clock.time, sys.clock.time + fluid_dt, sys.clock.step);
  const std::string tail = fmt::format(
      "\n  this state is not written: the snapshots and the checkpoint written before it stay as "
      "they were\n  solver: {}",
      solver_message);
  if (cells_per_step > 1)
    throw InputError(
        "[domain] key 'lid_velocity'",
        fmt::format("{}: the lid, at up to {:g} m/s, crosses {:.3g} cells of {:g} m in one fluid "
                    "step of {:g} s{}",
                    what, lid, cells_per_step, h, fluid_dt, tail),
        fmt::format("lower the lid velocity, or the fluid step (coupling_interval x dt) below "
                    "{:.3g} s",
                    h / lid));
  // An adaptive integrator that failed has already tried smaller steps: suggesting them again
  // would not help; its tolerances, or the fixed step, are what is left to change.
  const std::string integrator =
      settings.integrator == "adaptive"
          ? "[effects.fluid] integrator = \"fixed\" (now \"adaptive\"), or looser rtol and atol "
            "for the adaptive steps"
          : fmt::format(
                "[effects.fluid] integrator = \"adaptive\" (now \"{}\"), which lets "
                "the solver take smaller steps",
                settings.integrator);
  throw NumericalError(fmt::format(
      "{}\n  likely cause: the flow or the exchange with the grains changes too fast for a fluid "
      "step of {:g} s\n  try: a smaller [run] coupling_interval or dt; {}{}{}",
      what, fluid_dt, integrator,
      settings.method == "euler" ? "; method = \"ark324\" (now \"euler\")" : "", tail));
}

}  // namespace bedshear
