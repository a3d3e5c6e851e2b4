// The one place that lists every effect. Order here is the order of `bedshear info` and docs.
#include "effects/Registry.hpp"

#include "dem/Gravity.hpp"

namespace bedshear {

EffectRegistry builtin_effects() {
  EffectRegistry r;
  r.add<Gravity>();
  return r;
}

}  // namespace bedshear
