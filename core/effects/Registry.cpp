// The one place that lists every effect. Order here is the order of `bedshear info` and docs.
#include "effects/Registry.hpp"

#include "dem/Contacts.hpp"
#include "dem/Gravity.hpp"
#include "dem/Walls.hpp"
#include "fluid/FluidEffect.hpp"
#include "coupling/Drag.hpp"
#include "coupling/PressureGradientForce.hpp"
#include "coupling/VirtualMass.hpp"
#include "coupling/ViscousForce.hpp"
#include "coupling/VoidFraction.hpp"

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
  return r;
}

}  // namespace bedshear
