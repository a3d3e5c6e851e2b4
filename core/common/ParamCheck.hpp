#pragma once
// Checks of one value against its key's schema, shared by the scene reader and by effects
// built in C++ (make_effect), so that both refuse the same values.
#include <string>

#include "common/Schema.hpp"

namespace bedshear {

// x finite and within the key's bounds.
bool within_bounds(const ParamSpec& spec, double x);

// Why x is refused (not finite, or out of the key's bounds) and what to write instead, with the
// key's unit: the wording of both the scene reader and check_param.
struct BoundsRefusal {
  std::string what;
  std::string remedy;
};
BoundsRefusal bounds_refusal(const ParamSpec& spec, double x);

// A value set in C++: a key of `schema`, of its kind, within its bounds or choices. Throws
// InputError at "section.key" with the same wording as the scene reader.
void check_param(const SectionSchema& schema, const std::string& key, const Value& v);

}  // namespace bedshear
