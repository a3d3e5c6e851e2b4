#pragma once
// Wall time of a block, for the accuracy-cost tables.
#include <chrono>

namespace bedshear::verify {

class Timer {
 public:
  Timer() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace bedshear::verify
