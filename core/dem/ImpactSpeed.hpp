#pragma once
// The contact laws' refused time-step bound (HertzMindlin.hpp, hertz_stable_step) is computed
// for a head-on impact at `max_impact_speed`: a grain that starts faster than that can hit
// harder than the step was checked for, and the bound no longer holds.
#include <string>

#include "grains/GrainSet.hpp"

namespace bedshear {

// Throws InputError at `where` (e.g. "contacts.max_impact_speed") naming the fastest grain that
// starts above max_impact_speed, with the value that would admit it.
void refuse_grains_faster_than(const GrainSet& g, double max_impact_speed,
                               const std::string& where);

}  // namespace bedshear
