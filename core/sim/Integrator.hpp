#pragma once
// Velocity Verlet for the grains, in two halves around the force evaluation. Effective mass is
// m + added_mass so that an effect can treat part of the inertia implicitly (virtual mass).
#include "sim/System.hpp"

namespace bedshear {

// v += F/m dt/2; x += v dt; omega += T/I dt/2; wrap periodic axes. Fixed grains do not move.
void verlet_first_half(System& sys);
// v += F/m dt/2; omega += T/I dt/2.
void verlet_second_half(System& sys);

}  // namespace bedshear
