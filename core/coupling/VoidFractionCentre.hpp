#pragma once
// The whole grain in the cell holding its centre (CFDEM's `centre` void fraction). The fallback
// when a scene couples grains and liquid without naming a void-fraction kernel.
#include "coupling/VoidFractionKernel.hpp"

namespace bedshear {

class VoidFractionCentre final : public VoidFractionKernel {
 public:
  std::string_view name() const override { return "centre"; }
  void weights(const Grid& grid, const GrainSet& g, GrainWeights& out) const override;
};

}  // namespace bedshear
