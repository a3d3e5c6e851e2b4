#include "fluid/SolverFailure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/Error.hpp"

namespace bedshear {

namespace {
// Water and glass differ by 2.5, air and glass by 2 000, mercury and plastic by 15.
constexpr double kDensityRatioLimit = 1e6;
}  // namespace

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
  // A liquid far denser or lighter than any grain: no step size helps, the inputs are the cause.
  double solid_lo = std::numeric_limits<double>::infinity(), solid_hi = 0;
  for (const Material& m : sys.materials) {
    solid_lo = std::min(solid_lo, m.density);
    solid_hi = std::max(solid_hi, m.density);
  }
  const double rho = sys.fluid->density;
  if (solid_hi > 0 && (rho > kDensityRatioLimit * solid_hi || rho * kDensityRatioLimit < solid_lo))
    throw NumericalError(fmt::format(
        "{}\n  likely cause: the liquid's density, {:g} kg/m^3, against the grains' {:g} to {:g} "
        "kg/m^3: a ratio beyond {:g} either way puts forces or velocities out of reach of the "
        "solver\n  try: [effects.fluid] density within a factor {:g} of the grains'{}",
        what, rho, solid_lo, solid_hi, kDensityRatioLimit, kDensityRatioLimit, tail));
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
