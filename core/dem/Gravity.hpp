#pragma once
// Gravity: m g on every grain, and g handed to the liquid (which then carries the hydrostatic
// pressure, so buoyancy reaches the grains through the pressure-gradient force).
#include "common/Params.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

class Gravity final : public Effect {
 public:
  static SectionSchema schema();
  Gravity(const Params& p, System& sys);
  std::string_view name() const override { return "gravity"; }
  void setup(System& sys) override;
  void add_grain_forces(System& sys) override;
  GrainForce grain_force() const override { return {"force_gravity", "", "weight m g"}; }

 private:
  Vec3 g_;
};

}  // namespace bedshear
