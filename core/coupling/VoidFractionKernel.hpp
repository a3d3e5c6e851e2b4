#pragma once
// A void-fraction kernel: how a grain's volume is spread over the cells of the grid. Every kernel
// gives weights that sum to exactly 1 per grain (periodic axes wrap, walls keep what falls
// outside), so the solid volume on the grid equals the grains' volume to round-off.
#include <string_view>

#include "coupling/GrainWeights.hpp"
#include "grains/GrainSet.hpp"
#include "mesh/Grid.hpp"

namespace bedshear {

class VoidFractionKernel {
 public:
  virtual ~VoidFractionKernel() = default;
  virtual std::string_view name() const = 0;
  // Rebuilds `out` for every grain of `g` on `grid`.
  virtual void weights(const Grid& grid, const GrainSet& g, GrainWeights& out) const = 0;
};

}  // namespace bedshear
