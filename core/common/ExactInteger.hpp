#pragma once
// Whole numbers carried in doubles (grain ids in real lists, step counts): exact below 2^53, and
// only there is their conversion to an integer defined and the number the one written.
#include <cmath>

namespace bedshear {

constexpr double kExactIntegers = 9007199254740992.0;  // 2^53

// A grain id given as a double: whole, non-negative, exact.
inline bool is_grain_id(double id) {
  return id >= 0 && id == std::floor(id) && id < kExactIntegers;
}

}  // namespace bedshear
