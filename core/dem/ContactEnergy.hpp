#pragma once
// The energy of the contacts of an evaluated batch, for the energy probe (sim/EnergyTally.hpp).
// Per touching contact, with a = sqrt(R* d), S_t = kt a and the law of HertzMindlin.hpp:
//   elastic, normal:     integral of F_el = kn a d over d, 8/15 E* sqrt(R*) d^(5/2) = 2/5 kn a d^2
//   elastic, tangential: S_t |xi|^2 / 2 at the evaluated overlap
//   damping rate:        -(F_n - F_el) v_n - (F_t + S_t xi) . v_t   (zero while sliding)
// and per spring step (xi0 the spring before it, xi_trial its step before the Coulomb cap):
//   friction:            -F_t . (xi_trial - xi), mu |F_n| times the slip (Luding 2008)
//   spring step:         S_t |xi - xi0|^2 / 2, what loading the spring in a step takes beyond
//                        the energy it stores: O(dt^2) while it follows the motion, a jump where
//                        the cap sets the spring to carry the damping's share of the force too
//   stiffening:          (S_t - S_t0) |xi0|^2 / 2, S_t0 at the overlap the step started from
//                        (d + dt v_n); a spring the step ended gives up S_t0 |xi0|^2 / 2
// and the rolling resistance's -T_r . (w_i - w_j). The power of the contact's forces and torques
// on its grains is F . v_rel + T_r . (w_i - w_j), v_rel the contact-point velocity the damping
// used. Reads the batch only: the grains get the same bits with or without the tally.
#include "common/Vec3.hpp"
#include "dem/ContactBatch.hpp"
#include "sim/EnergyTally.hpp"

namespace bedshear {

// Adds the batch's contacts, evaluated with spring step `dt`, to `t`; `w` are the spins the
// damping used (for rolling resistance; a wall contact has j < 0 and a wall that does not spin).
void tally_contact_energy(const ContactBatch& b, double dt, const Vec3* w, EnergyTally& t);

}  // namespace bedshear
