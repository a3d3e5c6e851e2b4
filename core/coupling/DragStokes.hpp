#pragma once
// Stokes (1851) drag on an isolated sphere in creeping flow: K = 3 pi mu d, independent of the
// void fraction and of the Reynolds number. The reference of the settling-sphere check.
#include <numbers>

#include "coupling/DragLaw.hpp"

namespace bedshear {

class DragStokes final : public DragLaw {
 public:
  std::string_view name() const override { return "stokes"; }
  double coefficient(const DragInput& in) const override {
    return 3 * std::numbers::pi * in.mu * in.d;
  }
};

}  // namespace bedshear
