#pragma once
// The cell of a coordinate along one axis, clamped to [0, n - 1] before it becomes an int: a
// quotient beyond int's range (a box 1e300 m long, a point far outside) or NaN has no defined
// conversion, so the clamp is taken on the double.
#include <cmath>

namespace bedshear {

inline int clamped_cell(double quotient, int n) {
  const double f = std::floor(quotient);
  if (!(f > 0)) return 0;  // and NaN
  return f >= n - 1 ? n - 1 : static_cast<int>(f);
}

// A count of cells of at least one and at most `most`, from a quotient that may be huge or NaN.
inline int clamped_count(double quotient, int most) {
  if (!(quotient >= 1)) return 1;
  return quotient >= most ? most : static_cast<int>(quotient);
}

}  // namespace bedshear
