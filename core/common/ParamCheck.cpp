#include "common/ParamCheck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/Error.hpp"
#include "common/Suggest.hpp"

namespace bedshear {

bool within_bounds(const ParamSpec& s, double x) {
  const bool low = s.min_exclusive ? !(x > s.min) : !(x >= s.min);
  const bool high = s.max_exclusive ? !(x < s.max) : !(x <= s.max);
  const bool number = std::isfinite(x) || (s.infinity_allowed && x == HUGE_VAL);
  return number && !low && !high;
}

BoundsRefusal bounds_refusal(const ParamSpec& s, double x) {
  const std::string bounds = format_bounds(s);
  const std::string unit = s.unit.empty() || s.unit == "-" ? "" : " (" + s.unit + ")";
  if (!std::isfinite(x)) {
    // An unbounded key has no range to name: only finiteness refuses its value.
    const std::string finite =
        "write a finite number" +
        (bounds.empty() ? "" : (bounds[0] == '>' || bounds[0] == '<' ? " " : " in ") + bounds) +
        unit;
    if (s.infinity_allowed)
      return {fmt::format("value {:g} is neither a finite number nor inf", x),
              finite + ", or inf for no limit"};
    return {fmt::format("value {:g} is not a finite number", x), finite};
  }
  return {fmt::format("value {:g} is out of bounds {}", x, bounds),
          fmt::format("choose a value in {}{}", bounds, unit)};
}

namespace {

// Whether `v` holds what the Params getter of the key's kind reads.
bool of_kind(Kind k, const Value& v) {
  switch (k) {
    case Kind::Real:
      return std::holds_alternative<double>(v) || std::holds_alternative<long long>(v);
    case Kind::Integer:
      return std::holds_alternative<long long>(v);
    case Kind::Boolean:
      return std::holds_alternative<bool>(v);
    case Kind::Choice:
    case Kind::Text:
      return std::holds_alternative<std::string>(v);
    case Kind::Vector3:
      return std::holds_alternative<Vec3>(v);
    case Kind::RealList:
      return std::holds_alternative<std::vector<double>>(v);
    case Kind::Table:
      return std::holds_alternative<Table>(v);
  }
  return false;
}

}  // namespace

void check_param(const SectionSchema& schema, const std::string& key, const Value& v) {
  const std::string where = schema.name + "." + key;
  const ParamSpec* s = schema.find(key);
  if (!s) {
    std::string known;
    for (const auto& k : schema.keys()) known += (known.empty() ? "" : ", ") + k;
    throw InputError(where, "unknown key" + did_you_mean(key, schema.keys()),
                     known.empty() ? "this table takes no keys: remove it"
                                   : "remove it, or use one of: " + known);
  }
  if (!of_kind(s->kind, v))
    throw InputError(where, "expected " + kind_name(s->kind) + ", got " + format_value(v),
                     "give a value of kind " + kind_name(s->kind));
  // Every number the value holds, as the reader checks each element of an array.
  std::vector<double> xs;
  if (const auto* d = std::get_if<double>(&v)) xs = {*d};
  if (const auto* i = std::get_if<long long>(&v)) xs = {static_cast<double>(*i)};
  if (const auto* a = std::get_if<Vec3>(&v)) xs = {a->x, a->y, a->z};
  if (const auto* l = std::get_if<std::vector<double>>(&v)) xs = *l;
  if (const auto* t = std::get_if<Table>(&v))
    for (const auto& row : *t) xs.insert(xs.end(), row.begin(), row.end());
  for (double x : xs)
    if (!within_bounds(*s, x)) {
      const BoundsRefusal r = bounds_refusal(*s, x);
      throw InputError(where, r.what, r.remedy);
    }
  if (s->kind == Kind::Choice) {
    const std::string& str = std::get<std::string>(v);
    if (std::find(s->choices.begin(), s->choices.end(), str) == s->choices.end())
      throw InputError(where, "'" + str + "' is not a choice" + did_you_mean(str, s->choices),
                       "use one of " + format_bounds(*s));
  }
}

}  // namespace bedshear
