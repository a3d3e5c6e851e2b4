#pragma once
// Whether two arrays hold the same bits: determinism and restart are promised to the bit, which
// == on doubles does not test (-0 == 0, NaN != NaN).
#include <cstring>
#include <vector>

namespace bedshear::test {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  // memcmp takes no null pointer, and an empty vector's data() may be one.
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace bedshear::test
