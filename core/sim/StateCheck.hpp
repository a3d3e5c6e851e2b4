#pragma once
// The time loop's guard against NaN and runaway: after every fluid step, before any observer
// writes the state, every grain must be finite and inside the box (its centre at most one
// radius beyond a wall), and so must the liquid's velocity. A failure is a NumericalError that
// names the grain (or cell), the time and the likely cause, so the last snapshot and checkpoint
// written are the last good ones. O(grains + cells), small against one fluid step.
#include "sim/System.hpp"

namespace bedshear {

void check_state(const System& sys);

}  // namespace bedshear
