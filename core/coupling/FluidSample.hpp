#pragma once
// A fluid field sampled at every grain after each fluid step (kernel average with the shared
// weights), for the forces that are then applied at each DEM step.
#include <vector>

#include "coupling/CouplingState.hpp"

namespace bedshear {

inline void sample_at_grains(System& sys, const std::vector<Vec3>& field, std::vector<Vec3>& out) {
  const GrainSet& g = sys.grains;
  out.assign(g.size(), {});
  if (g.empty()) return;
  const GrainWeights& w = grain_weights(sys);
  for (std::size_t i = 0; i < g.size(); ++i) out[i] = w.sample(i, field);
}

}  // namespace bedshear
