#include "scene/TomlValidate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "common/Error.hpp"
#include "common/ParamCheck.hpp"
#include "common/Suggest.hpp"
#include "scene/TomlDepth.hpp"

namespace bedshear {

std::string where(const toml::value& v, const std::string& file) {
  const auto loc = v.location();
  if (loc.line() == 0) return file;
  return fmt::format("{}:{}", file, loc.line());
}

namespace {

struct Ctx {
  const ParamSpec& spec;
  const std::string& label;
  const std::string& file;
  std::string key_name() const { return label + " key '" + spec.key + "'"; }
  [[noreturn]] void fail(const toml::value& v, const std::string& what,
                         const std::string& remedy) const {
    std::string w = where(v, file) + ": " + key_name();
    const std::string line = v.location().line_str();
    if (!line.empty() && v.location().line() != 0) w += "\n  | " + line;
    throw InputError(w, what, remedy);
  }
};

std::string expected_form(const ParamSpec& s) {
  switch (s.kind) {
    case Kind::Real:
      return "a number";
    case Kind::Integer:
      return "a whole number";
    case Kind::Boolean:
      return "true or false";
    case Kind::Choice:
      return "one of " + format_bounds(s);
    case Kind::Text:
      return "a string in quotes";
    case Kind::Vector3:
      return "three numbers, [x, y, z]";
    case Kind::RealList:
      return "a list of numbers, [a, b, ...]";
    case Kind::Table:
      return "a list of rows of numbers, [[a, b], [c, d], ...]";
  }
  return "?";
}

std::string type_of(const toml::value& v) {
  if (v.is_integer()) return "an integer";
  if (v.is_floating()) return "a number";
  if (v.is_boolean()) return "a boolean";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  if (v.is_table()) return "a table";
  return "a date or time";
}

double number(const toml::value& v, const Ctx& c) {
  if (v.is_floating()) return v.as_floating();
  if (v.is_integer()) return static_cast<double>(v.as_integer());
  c.fail(v, "expected " + expected_form(c.spec) + ", got " + type_of(v),
         "write " + expected_form(c.spec) +
             (c.spec.unit.empty() || c.spec.unit == "-" ? "" : " in " + c.spec.unit));
}

void check_bounds(double x, const toml::value& v, const Ctx& c) {
  const ParamSpec& s = c.spec;
  if (!within_bounds(s, x)) {
    const BoundsRefusal r = bounds_refusal(s, x);
    c.fail(v, r.what, r.remedy);
  }
}

// toml11 reads a decimal integer too large for 64 bits as the largest one, silently; the
// source token tells whether it fit.
bool integer_token_fits(const toml::value& v) {
  const auto loc = v.location();
  const std::string& line = loc.line_str();
  if (loc.line() == 0 || loc.column() == 0 || loc.column() - 1 + loc.region() > line.size())
    return true;
  std::string token;
  for (char ch : line.substr(loc.column() - 1, loc.region()))
    if (ch != '_' && ch != '+') token += ch;
  int base = 10;
  if (token.size() > 2 && token[0] == '0' &&
      (token[1] == 'x' || token[1] == 'o' || token[1] == 'b')) {
    base = token[1] == 'x' ? 16 : token[1] == 'o' ? 8 : 2;
    token = token.substr(2);
  }
  long long out = 0;
  const auto r = std::from_chars(token.data(), token.data() + token.size(), out, base);
  return r.ec != std::errc::result_out_of_range;
}

std::vector<double> numbers(const toml::value& v, const Ctx& c) {
  if (!v.is_array())
    c.fail(v, "expected " + expected_form(c.spec) + ", got " + type_of(v),
           "write " + expected_form(c.spec));
  std::vector<double> out;
  for (const auto& e : v.as_array()) {
    out.push_back(number(e, c));
    check_bounds(out.back(), e, c);
  }
  return out;
}

Value convert(const toml::value& v, const Ctx& c) {
  const ParamSpec& s = c.spec;
  auto wrong = [&]() {
    c.fail(v, "expected " + expected_form(s) + ", got " + type_of(v), "write " + expected_form(s));
  };
  switch (s.kind) {
    case Kind::Real: {
      const double x = number(v, c);
      check_bounds(x, v, c);
      return x;
    }
    case Kind::Integer: {
      if (!v.is_integer()) wrong();
      if (!integer_token_fits(v))
        c.fail(v, "the integer does not fit in 64 bits",
               fmt::format("choose a value in {}", format_bounds(s)));
      const auto i = static_cast<long long>(v.as_integer());
      const double x = static_cast<double>(i);  // exact for every bound a schema sets
      if (!within_bounds(s, x))
        c.fail(v, fmt::format("value {} is out of bounds {}", i, format_bounds(s)),
               fmt::format("choose a value in {}", format_bounds(s)));
      return i;
    }
    case Kind::Boolean:
      if (!v.is_boolean()) wrong();
      return v.as_boolean();
    case Kind::Choice: {
      if (!v.is_string()) wrong();
      const std::string str = v.as_string().str;
      if (std::find(s.choices.begin(), s.choices.end(), str) == s.choices.end())
        c.fail(v, "'" + str + "' is not a choice" + did_you_mean(str, s.choices),
               "use one of " + format_bounds(s));
      return str;
    }
    case Kind::Text:
      if (!v.is_string()) wrong();
      return std::string(v.as_string().str);
    case Kind::Vector3: {
      const auto n = numbers(v, c);
      if (n.size() != 3)
        c.fail(v, fmt::format("expected 3 numbers, got {}", n.size()), "write [x, y, z]");
      return Vec3{n[0], n[1], n[2]};
    }
    case Kind::RealList:
      return numbers(v, c);
    case Kind::Table: {
      if (!v.is_array()) wrong();
      Table t;
      for (const auto& row : v.as_array()) t.push_back(numbers(row, c));
      return t;
    }
  }
  wrong();
  return {};
}

}  // namespace

Params validate_table(const toml::value& table, const SectionSchema& schema,
                      const std::string& label, const std::string& file) {
  if (!table.is_table())
    throw InputError(where(table, file) + ": " + label, "expected a table, got " + type_of(table),
                     "write it as [" + schema.name + "] followed by key = value lines");
  Params p(schema.name);
  std::vector<std::string> keys;
  for (const auto& kv : table.as_table()) keys.push_back(kv.first);
  std::sort(keys.begin(), keys.end());  // deterministic order of messages
  for (const auto& key : keys) {
    const toml::value& v = table.as_table().at(key);
    const ParamSpec* spec = schema.find(key);
    if (!spec) {
      std::string known;
      for (const auto& k : schema.keys()) known += (known.empty() ? "" : ", ") + k;
      throw InputError(where(v, file) + ": " + label + " key '" + key + "'",
                       "unknown key" + did_you_mean(key, schema.keys()),
                       known.empty() ? "this table takes no keys: remove it"
                                     : "remove it, or use one of: " + known);
    }
    p.set(key, convert(v, Ctx{*spec, label, file}));
  }
  for (const auto& spec : schema.params) {
    if (p.has(spec.key)) continue;
    if (!spec.default_value)
      throw InputError(where(table, file) + ": " + label,
                       "required key '" + spec.key + "' is missing (" + spec.doc + ")",
                       "add " + spec.key + " = <" + kind_name(spec.kind) + ">" +
                           (spec.unit.empty() || spec.unit == "-" ? "" : " in " + spec.unit));
    p.set(spec.key, *spec.default_value);
  }
  return p;
}

toml::value parse_toml(const std::string& text, const std::string& name) {
  const TomlDepth d = toml_depth(text);
  if (d.depth > kMaxTomlDepth)
    throw InputError(
        fmt::format("{}:{}", name, d.line),
        fmt::format(
            "arrays, inline tables or dotted keys nest {} levels deep (at most {} are read)",
            d.depth, kMaxTomlDepth),
        "check the brackets and dots: scenes nest three levels at most");
  std::istringstream in(text);
  return toml::parse(in, name);
}

Params parse_params_text(const std::string& text, const SectionSchema& schema,
                         const std::string& label, const std::string& name) {
  toml::value root;
  try {
    root = parse_toml(text, name);
  } catch (const toml::exception& e) {
    throw InputError(name, std::string("malformed value:\n") + e.what(),
                     "check the quoting and brackets of the values given");
  }
  return validate_table(root, schema, label, name);
}

}  // namespace bedshear
