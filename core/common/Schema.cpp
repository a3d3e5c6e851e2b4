#include "common/Schema.hpp"

#include <fmt/format.h>

#include <cmath>

namespace bedshear {

namespace {
ParamSpec make(std::string key, Kind kind, std::string unit, std::string doc) {
  ParamSpec p;
  p.key = std::move(key);
  p.kind = kind;
  p.unit = std::move(unit);
  p.doc = std::move(doc);
  return p;
}
}  // namespace

ParamSpec real(std::string key, std::string unit, std::string doc) {
  return make(std::move(key), Kind::Real, std::move(unit), std::move(doc));
}
ParamSpec integer(std::string key, std::string doc) {
  return make(std::move(key), Kind::Integer, "", std::move(doc));
}
ParamSpec boolean(std::string key, std::string doc) {
  return make(std::move(key), Kind::Boolean, "-", std::move(doc));
}
ParamSpec choice(std::string key, std::vector<std::string> choices, std::string doc) {
  ParamSpec p = make(std::move(key), Kind::Choice, "-", std::move(doc));
  p.choices = std::move(choices);
  return p;
}
ParamSpec text(std::string key, std::string doc) {
  return make(std::move(key), Kind::Text, "-", std::move(doc));
}
ParamSpec vector3(std::string key, std::string unit, std::string doc) {
  return make(std::move(key), Kind::Vector3, std::move(unit), std::move(doc));
}
ParamSpec real_list(std::string key, std::string unit, std::string doc) {
  return make(std::move(key), Kind::RealList, std::move(unit), std::move(doc));
}
ParamSpec table(std::string key, std::string unit, std::string doc) {
  return make(std::move(key), Kind::Table, std::move(unit), std::move(doc));
}

const ParamSpec* SectionSchema::find(const std::string& key) const {
  for (const auto& p : params)
    if (p.key == key) return &p;
  return nullptr;
}

std::vector<std::string> SectionSchema::keys() const {
  std::vector<std::string> k;
  for (const auto& p : params) k.push_back(p.key);
  return k;
}

std::string kind_name(Kind k) {
  switch (k) {
    case Kind::Real:
      return "real";
    case Kind::Integer:
      return "integer";
    case Kind::Boolean:
      return "boolean";
    case Kind::Choice:
      return "choice";
    case Kind::Text:
      return "string";
    case Kind::Vector3:
      return "[x, y, z]";
    case Kind::RealList:
      return "list of reals";
    case Kind::Table:
      return "table of rows";
  }
  return "?";
}

std::string format_value(const Value& v, bool exact) {
  struct V {
    bool exact;
    std::string num(double d) const {
      return exact ? fmt::format("{:.17g}", d) : fmt::format("{:g}", d);
    }
    std::string operator()(double d) const { return num(d); }
    std::string operator()(long long i) const { return std::to_string(i); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::string& s) const { return "\"" + s + "\""; }
    std::string operator()(const Vec3& a) const {
      return fmt::format("[{}, {}, {}]", num(a.x), num(a.y), num(a.z));
    }
    std::string operator()(const std::vector<double>& l) const {
      std::string s = "[";
      for (std::size_t i = 0; i < l.size(); ++i) s += (i ? ", " : "") + num(l[i]);
      return s + "]";
    }
    std::string operator()(const Table& t) const {
      std::string s = "[";
      for (std::size_t i = 0; i < t.size(); ++i) s += (i ? ", " : "") + (*this)(t[i]);
      return s + "]";
    }
  };
  return std::visit(V{exact}, v);
}

std::string format_bounds(const ParamSpec& p) {
  const bool lo = std::isfinite(p.min), hi = std::isfinite(p.max);
  // Integer bounds in full: %g would print 2147483647 as 2.14748e+09.
  auto num = [&](double v) {
    return p.kind == Kind::Integer ? fmt::format("{:.0f}", v) : fmt::format("{:g}", v);
  };
  if (!p.choices.empty()) {
    std::string s;
    for (std::size_t i = 0; i < p.choices.size(); ++i) s += (i ? " | " : "") + p.choices[i];
    return s;
  }
  if (lo && hi)
    return fmt::format("{}{}, {}{}", p.min_exclusive ? "(" : "[", num(p.min), num(p.max),
                       p.max_exclusive ? ")" : "]");
  if (lo) return fmt::format("{} {}", p.min_exclusive ? ">" : ">=", num(p.min));
  if (hi) return fmt::format("{} {}", p.max_exclusive ? "<" : "<=", num(p.max));
  return "";
}

}  // namespace bedshear
