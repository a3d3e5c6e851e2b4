#pragma once
// Validated parameter values of one section or effect: plain data, no file format behind it.
// Every key of the section's schema is present (defaults filled in by the reader).
#include <map>
#include <string>

#include "common/Schema.hpp"

namespace bedshear {

class Params {
 public:
  Params() = default;
  explicit Params(std::string section) : section_(std::move(section)) {}

  void set(const std::string& key, Value v) { values_[key] = std::move(v); }
  bool has(const std::string& key) const { return values_.count(key) != 0; }

  double real(const std::string& key) const;
  long long integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  const std::string& text(const std::string& key) const;  // also for Kind::Choice
  Vec3 vector3(const std::string& key) const;
  const std::vector<double>& real_list(const std::string& key) const;
  const Table& table(const std::string& key) const;
  const Value& value(const std::string& key) const;

  const std::string& section() const { return section_; }
  const std::map<std::string, Value>& values() const { return values_; }

  // Every key of `schema` at its default; throws for required keys (none given here).
  static Params defaults(const SectionSchema& schema);

 private:
  template <class T>
  const T& get(const std::string& key) const;
  std::string section_;
  std::map<std::string, Value> values_;
};

}  // namespace bedshear
