#pragma once
// Probe `fluid_velocity`: the liquid velocity at given points, interpolated trilinearly between
// cell centres; across z the floor (u = 0) and the lid (u = lid speed) are nodes too, beyond the
// outer centres in y the outer value holds, and x is periodic. Linear profiles are exact.
#include <vector>

#include "common/Params.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

class FluidVelocity final : public Effect {
 public:
  static SectionSchema schema();
  FluidVelocity(const Params& p, System& sys);
  std::string_view name() const override { return "fluid_velocity"; }
  void probe(const System& sys, std::map<std::string, double>& out) const override;

  static Vec3 at(const System& sys, const Vec3& x);  // m/s

 private:
  std::vector<Vec3> points_;
};

}  // namespace bedshear
