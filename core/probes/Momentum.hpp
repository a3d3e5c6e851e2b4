#pragma once
// Probe `momentum`: the total momentum of the grains, sum m v, and of the liquid, sum over the
// cells of rho_f alpha u V_cell, for momentum budgets against the walls' impulses (wall_force).
#include "common/Params.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

class Momentum final : public Effect {
 public:
  static SectionSchema schema();
  Momentum(const Params&, System&) {}
  std::string_view name() const override { return "momentum"; }
  void probe(const System& sys, std::map<std::string, double>& out) const override;
};

}  // namespace bedshear
