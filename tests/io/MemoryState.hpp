#pragma once
// An in-memory checkpoint for restart tests: what StateWriter puts, StateReader gives back.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sim/Archive.hpp"

namespace bedshear::test {

class MemoryState final : public StateWriter, public StateReader {
 public:
  void put(const std::string& n, const std::vector<double>& d) override { real_[n] = d; }
  void put(const std::string& n, const std::vector<std::int64_t>& d) override { int_[n] = d; }
  std::vector<double> get_real(const std::string& n) const override { return real_.at(n); }
  std::vector<std::int64_t> get_int(const std::string& n) const override { return int_.at(n); }
  bool has(const std::string& n) const override { return real_.count(n) || int_.count(n); }

 private:
  std::map<std::string, std::vector<double>> real_;
  std::map<std::string, std::vector<std::int64_t>> int_;
};

// A reader that hides one dataset of another: a checkpoint written before it existed, or one
// that lost it.
class Without final : public StateReader {
 public:
  Without(const StateReader& r, std::string hidden) : r_(r), hidden_(std::move(hidden)) {}
  std::vector<double> get_real(const std::string& n) const override { return r_.get_real(n); }
  std::vector<std::int64_t> get_int(const std::string& n) const override { return r_.get_int(n); }
  bool has(const std::string& n) const override { return n != hidden_ && r_.has(n); }

 private:
  const StateReader& r_;
  std::string hidden_;
};

}  // namespace bedshear::test
