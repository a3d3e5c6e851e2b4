#pragma once
// The parameter schema: every key a scene may set, with unit, default, bounds and a doc string.
// The scene reader validates against it, `bedshear info` prints it, and docs/ are generated from
// it, so each key is described exactly once.
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common/Vec3.hpp"

namespace bedshear {

enum class Kind { Real, Integer, Boolean, Choice, Text, Vector3, RealList, Table };

using Table = std::vector<std::vector<double>>;  // rows of numbers, e.g. (time, velocity)
using Value = std::variant<double, long long, bool, std::string, Vec3, std::vector<double>, Table>;

struct ParamSpec {
  std::string key;
  Kind kind = Kind::Real;
  std::string unit;                    // SI unit, "" when dimensionless, "-" for non-numbers
  std::optional<Value> default_value;  // nullopt: the key is required
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;  // the bound itself is not allowed
  bool max_exclusive = false;
  bool infinity_allowed = false;     // +inf means "no limit" (a time range open at its end)
  std::vector<std::string> choices;  // for Kind::Choice
  std::string doc;

  // Fluent helpers keep schema tables short and readable.
  ParamSpec& def(Value v) {
    default_value = std::move(v);
    return *this;
  }
  ParamSpec& range(double lo, double hi) {
    min = lo;
    max = hi;
    return *this;
  }
  ParamSpec& above(double lo) {
    min = lo;
    min_exclusive = true;
    return *this;
  }
  ParamSpec& at_least(double lo) {
    min = lo;
    return *this;
  }
  ParamSpec& below(double hi) {
    max = hi;
    max_exclusive = true;
    return *this;
  }
  ParamSpec& at_most(double hi) {
    max = hi;
    return *this;
  }
  ParamSpec& or_infinity() {
    infinity_allowed = true;
    return *this;
  }
  bool required() const { return !default_value.has_value(); }
};

ParamSpec real(std::string key, std::string unit, std::string doc);
ParamSpec integer(std::string key, std::string doc);
ParamSpec boolean(std::string key, std::string doc);
ParamSpec choice(std::string key, std::vector<std::string> choices, std::string doc);
ParamSpec text(std::string key, std::string doc);
ParamSpec vector3(std::string key, std::string unit, std::string doc);
ParamSpec real_list(std::string key, std::string unit, std::string doc);
ParamSpec table(std::string key, std::string unit, std::string doc);

// A named group of keys: one effect, or one section of the scene file.
struct SectionSchema {
  std::string name;
  std::string doc;
  std::vector<ParamSpec> params;
  std::vector<std::string> requires_effects;  // other effects that must be in the scene

  const ParamSpec* find(const std::string& key) const;
  std::vector<std::string> keys() const;
};

std::string kind_name(Kind k);
// As TOML would write it; numbers with %g, or with `exact` to the last bit (17 digits).
std::string format_value(const Value& v, bool exact = false);
// "[0, 1]", "> 0", "" when unbounded.
std::string format_bounds(const ParamSpec& p);

}  // namespace bedshear
