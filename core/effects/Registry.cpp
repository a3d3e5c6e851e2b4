// The one place that lists every effect. Order here is the order of `bedshear info` and docs
// only: the time loop runs the phases in their declared order (sim/Effect.hpp).
#include "effects/Registry.hpp"

#include "coupling/Drag.hpp"
#include "coupling/PressureGradientForce.hpp"
#include "coupling/VirtualMass.hpp"
#include "coupling/ViscousForce.hpp"
#include "coupling/VoidFraction.hpp"
#include "dem/Contacts.hpp"
#include "dem/Gravity.hpp"
#include "dem/Walls.hpp"
#include "fluid/FluidEffect.hpp"
#include "probes/Energy.hpp"
#include "probes/FlowRate.hpp"
#include "probes/FluidVelocity.hpp"
#include "probes/Momentum.hpp"
#include "probes/WallForce.hpp"

namespace bedshear {

EffectRegistry builtin_effects() {
  EffectRegistry r;
  r.add<Gravity>();
  r.add<Contacts>();
  r.add<Walls>();
  r.add<FluidEffect>();
  r.add<VoidFraction>();
  r.add<Drag>();
  r.add<PressureGradientForce>();
  r.add<ViscousForce>();
  r.add<VirtualMass>();
  // Probes: they only measure (and see the step's forces in grain_forces_added).
  r.add_probe<WallForce>();
  r.add_probe<FlowRate>();
  r.add_probe<FluidVelocity>();
  r.add_probe<Momentum>();
  r.add_probe<Energy>();
  return r;
}

}  // namespace bedshear
