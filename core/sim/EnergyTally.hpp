#pragma once
// What the contact effects add up for the energy probe (probes/Energy.hpp) at one force
// evaluation: the power of their forces on the grains and of the damping, the energy friction
// dissipated in the step and the elastic energy stored at the evaluated state. Present in System
// only when the scene asks for the probe: without it the contact effects tally nothing.
namespace bedshear {

struct EnergyTally {
  // Rates at this evaluation, W, with the velocities the damping used (the full-step estimates).
  double contact_power = 0;  // of every contact force and torque on the grains
  double damping = 0;        // dissipated by the normal and tangential damping, >= 0
  double rolling = 0;        // dissipated by rolling resistance, >= 0
  double lid_power = 0;      // of the lid's contact forces, moving with it
  // Over the spring step that ends at this evaluation, J.
  double friction = 0;  // mu |F_n| times the slip
  // S_t |xi - xi_before|^2 / 2: what the spring's loading in steps takes beyond the energy it
  // stores (O(dt^2) while it follows the motion; the jump where the Coulomb cap hands the
  // damping's share of the force to the spring).
  double spring_step = 0;
  // What the tangential springs gained at fixed stretch as their stiffness followed the overlap,
  // |xi|^2 dS_t / 2: Mindlin's incremental spring is not conservative.
  double stiffening = 0;
  // At the evaluated state, J.
  double elastic_normal = 0;      // 8/15 E* sqrt(R*) d^(5/2) per contact
  double elastic_tangential = 0;  // S_t |xi|^2 / 2 per contact
};

}  // namespace bedshear
