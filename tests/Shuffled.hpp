#pragma once
// A permutation of n grains drawn from `seed` (Fisher-Yates with mt19937, the same on every
// library), for the tests of the grain order.
#include <random>
#include <vector>

#include "grains/Permutation.hpp"

namespace bedshear::test {

inline Permutation shuffled(std::size_t n, unsigned seed) {
  std::vector<std::int32_t> from(n);
  for (std::size_t k = 0; k < n; ++k) from[k] = static_cast<std::int32_t>(k);
  std::mt19937 rng(seed);
  for (std::size_t i = n - 1; i > 0; --i) std::swap(from[i], from[rng() % (i + 1)]);
  return Permutation::of(from);
}

}  // namespace bedshear::test
