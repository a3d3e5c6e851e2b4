#pragma once
// Velocity Verlet for the grains, in two halves around the force evaluation. Effective mass is
// m + added_mass so that an effect can treat part of the inertia implicitly (virtual mass).
//
// Forces are evaluated after the drift, when the grains carry v(n+1/2). A damping force
// evaluated there lags by half a step, a first-order error (LIGGGHTS: e = 0.0492 for 0.051 at
// dt = 1e-6 s). The first half therefore also sets the full-step estimate
//   v*(n+1) = v(n+1/2) + dt/2 a(n)   (= v(n+1/2) + [v(n+1/2) - v(n-1/2)] / 2)
// in GrainSet::velocity_estimate (and omega_estimate), second order and made of every force
// acting on the grain. Simulation::initialise sets it to v(0) for the evaluation at t = 0.
#include "sim/System.hpp"

namespace bedshear {

// v += F/m dt/2; x += v dt; omega += T/I dt/2; wrap periodic axes; v* = v + F/m dt/2 (same for
// omega). Fixed grains do not move (v* = v). F and T are read, not changed: the caller clears
// them before the new step's forces are added.
void verlet_first_half(System& sys);
// v += F/m dt/2; omega += T/I dt/2.
void verlet_second_half(System& sys);

}  // namespace bedshear
