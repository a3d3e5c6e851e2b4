#pragma once
// The energy of the contacts of an evaluated batch, for the energy probe (sim/EnergyTally.hpp).
// Per touching contact, with a = sqrt(R* d) and the law of HertzMindlin.hpp:
//   elastic, normal:     integral of F_el = kn a d over d, 8/15 E* sqrt(R*) d^(5/2) = 2/5 kn a d^2
//   elastic, tangential: S_t |xi|^2 / 2, S_t = kt a (the spring at the evaluated overlap)
//   damping rate:        -(F_n - F_el) v_n - (F_t + S_t xi) . v_t   (zero while sliding)
//   friction:            -F_t . (xi_trial - xi), the slip the Coulomb cap took from the spring
//                        step xi_trial (Luding 2008: mu |F_n| times the slip distance)
//   rolling:             -T_r . (w_i - w_j)
// and the power of the contact's forces and torques on its grains, F . v_rel + T_r . (w_i - w_j),
// v_rel the contact-point velocity the damping used. Reads the batch only: the forces the
// grains get are the same bits with or without the tally.
#include "common/Vec3.hpp"
#include "dem/ContactBatch.hpp"
#include "sim/EnergyTally.hpp"

namespace bedshear {

// Adds the batch's contacts, evaluated with spring step `dt`, to `t`; `w` are the spins the
// damping used (for rolling resistance; a wall contact has j < 0 and a wall that does not spin).
void tally_contact_energy(const ContactBatch& b, double dt, const Vec3* w, EnergyTally& t);

}  // namespace bedshear
