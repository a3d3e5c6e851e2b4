#pragma once
// What a user reads when the liquid solver fails mid-run: the fluid step and time, the likely
// cause and the settings to try, instead of ARKODE's own words (kept at the end, for reference).
// When the lid moves more than one cell per fluid step the scene asks for what no step of this
// size can follow: that is an InputError naming lid_velocity (exit status 2); otherwise a
// NumericalError. Either way the state is not written: the files written before stay.
#include <string>

#include "sim/System.hpp"

namespace bedshear {

struct FluidSettingsNames {
  std::string method;      // fluid.method
  std::string integrator;  // fluid.integrator
};

[[noreturn]] void report_solver_failure(const System& sys, double fluid_dt,
                                        const FluidSettingsNames& settings,
                                        const std::string& solver_message);

}  // namespace bedshear
