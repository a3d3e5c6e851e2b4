#include "dem/SpatialOrder.hpp"

#include <algorithm>
#include <numeric>

#include "common/CellIndex.hpp"

namespace bedshear {

namespace {

constexpr int kMortonCells = (1 << 21) - 1;  // cells a side that 21 bits of a key hold

// The 21 low bits of v spread to every third bit.
std::uint64_t spread3(std::uint32_t v) {
  std::uint64_t x = v & 0x1fffffU;
  x = (x | x << 32U) & 0x1f00000000ffffULL;
  x = (x | x << 16U) & 0x1f0000ff0000ffULL;
  x = (x | x << 8U) & 0x100f00f00f00f00fULL;
  x = (x | x << 4U) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2U) & 0x1249249249249249ULL;
  return x;
}

}  // namespace

std::uint64_t morton_index(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return spread3(x) | spread3(y) << 1U | spread3(z) << 2U;
}

Permutation spatial_order(const GrainSet& g, const Domain& d, double cell) {
  const std::size_t n = g.size();
  if (n < 2 || !(cell > 0)) return {};
  const Vec3 L = d.size();
  std::uint32_t nc[3];
  for (int a = 0; a < 3; ++a)
    nc[a] = static_cast<std::uint32_t>(clamped_count(L[a] / cell, kMortonCells));
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t c[3];
    for (int a = 0; a < 3; ++a) {
      // Grains pushed slightly out of a wall go to the boundary cell, as in the neighbour list.
      // A grain gone non-finite (the run stops on it after this step) goes to cell 0.
      c[a] = static_cast<std::uint32_t>(
          clamped_cell((g.position[i][a] - d.lo[a]) / L[a] * nc[a], static_cast<int>(nc[a])));
    }
    key[i] = morton_index(c[0], c[1], c[2]);
  }
  std::vector<std::int32_t> from(n);
  std::iota(from.begin(), from.end(), 0);
  std::sort(from.begin(), from.end(), [&](std::int32_t a, std::int32_t b) {
    return key[a] != key[b] ? key[a] < key[b] : g.id[a] < g.id[b];
  });
  bool same = true;
  for (std::size_t k = 0; same && k < n; ++k) same = from[k] == static_cast<std::int32_t>(k);
  if (same) return {};
  return Permutation::of(std::move(from));
}

}  // namespace bedshear
