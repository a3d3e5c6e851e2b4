#pragma once
// The implicit return flow's state (Drag, return_flow = "implicit"; docs/coupling.md), shared
// with the pressure-gradient force, which takes the pressure part of the answer. The drag is its
// one writer:
//   grains_to_cells    the interval's totals for the liquid: the pressure part's impulse and, per
//                      grain, the z impulse of the drag part owed to the liquid (from the drift's
//                      time integral, which then restarts)
//   add_exchange       drag_k = K (1 - alpha)/alpha and pressure_k = K (1 - alpha)/alpha^2 of
//                      each grain, vseen = its mean velocity over the interval before; the
//                      running sum restarts
//   add_grain_forces   at each DEM step the running mean <v> = (vsum + v)/(count + 1) and the
//                      drift <v> - vseen: the drag's answer -drag_k drift and, with a
//                      pressure-gradient force in the scene, the pressure's -pressure_k drift,
//                      in one pass over the grains (they share the running mean), and the
//                      drift's time integral sum h drift
// The pressure-gradient force hands the totals to the liquid (add_exchange) and counts them
// (fluid_advanced). The drag owns this state and publishes it in the coupling state; the
// pressure-gradient force asks for its part when it is built (CouplingState::
// return_flow_pressure). Per-grain integrals, not running totals, keep the DEM step's pass free
// of a sum over the grains (which would chain every grain's addition to the one before).
#include <cstddef>
#include <vector>

#include "common/Vec3.hpp"

namespace bedshear {

struct ReturnFlow {
  std::vector<double> drag_k, pressure_k;  // N s/m, per grain (empty: lagged return flow)
  std::vector<Vec3> vseen;                 // mean grain velocity over the interval before, m/s
  std::vector<Vec3> vsum;                  // sum of the grain velocities of this interval, m/s
  long long count = 0;                     // evaluations in vsum
  bool answered = false;                   // the last evaluation applied the pressure's part
  std::vector<Vec3> drift_time;            // sum of h drift over this interval, m, per grain
  // The interval before's totals, for the liquid (grains_to_cells to fluid_advanced).
  Vec3 impulse;                  // of the pressure's part, N s
  std::vector<double> liquid_z;  // of the drag's part along z, owed to the liquid, N s

  // The pressure's part of the last evaluation's answer is minus this, N.
  Vec3 pressure_force(std::size_t i) const {
    return pressure_k[i] * ((1.0 / static_cast<double>(count)) * vsum[i] - vseen[i]);
  }
  // The pressure part's impulse given to the grains over this interval so far, N s.
  Vec3 pending_impulse() const {
    Vec3 j;
    if (pressure_k.size() == drift_time.size())
      for (std::size_t i = 0; i < drift_time.size(); ++i) j -= pressure_k[i] * drift_time[i];
    return j;
  }
  // The drag part's z impulse owed to the liquid for grain i over this interval so far, N s.
  double owed_liquid_z(std::size_t i) const { return -drag_k[i] * drift_time[i].z; }
  // The same summed over the grains, N s.
  double pending_liquid_z() const {
    double z = 0;
    if (drag_k.size() == drift_time.size())
      for (std::size_t i = 0; i < drift_time.size(); ++i) z += owed_liquid_z(i);
    return z;
  }
};

}  // namespace bedshear
