#pragma once
// An effect built in C++ without a scene file: its schema's defaults with some keys overridden
// (not validated: the scene reader is what checks keys). For tests, verification cases and
// programs that assemble a Simulation by hand.
#include <map>
#include <memory>
#include <string>

#include "common/Params.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

template <class E>
std::unique_ptr<Effect> make_effect(System& sys, const std::map<std::string, Value>& set = {}) {
  Params p = Params::defaults(E::schema());
  for (const auto& [k, v] : set) p.set(k, v);
  return std::make_unique<E>(p, sys);
}

}  // namespace bedshear
