#pragma once
// An in-memory checkpoint for restart tests: what StateWriter puts, StateReader gives back.
#include <cstdint>
#include <map>
#include <string>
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

}  // namespace bedshear::test
