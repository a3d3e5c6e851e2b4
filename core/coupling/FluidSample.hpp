#pragma once
// A fluid field sampled at every grain after each fluid step (kernel average with the shared
// weights), for the forces that are then applied at each DEM step.
#include <vector>

#include "coupling/CouplingState.hpp"

namespace bedshear {

inline void sample_at_grains(System& sys, GrainSamples::Field field, std::vector<Vec3>& out) {
  if (sys.grains.empty()) {
    out.clear();
    return;
  }
  out = fluid_at_grains(sys, field);
}

}  // namespace bedshear
