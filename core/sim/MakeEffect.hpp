#pragma once
// An effect built in C++ without a scene file: its schema's defaults with some keys overridden,
// each checked against the schema as the scene reader checks it (key, kind, bounds, choices).
// For tests, verification cases and programs that assemble a Simulation by hand.
#include <map>
#include <memory>
#include <string>

#include "common/ParamCheck.hpp"
#include "common/Params.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

template <class E>
std::unique_ptr<Effect> make_effect(System& sys, const std::map<std::string, Value>& set = {}) {
  const SectionSchema schema = E::schema();
  Params p = Params::defaults(schema);
  for (const auto& [k, v] : set) {
    check_param(schema, k, v);
    p.set(k, v);
  }
  return std::make_unique<E>(p, sys);
}

}  // namespace bedshear
