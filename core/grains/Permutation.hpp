#pragma once
// A new order of the grains' rows, and the gather that applies it to any per-grain array. The
// grains are kept in a spatial order (dem/SpatialOrder.hpp) so that neighbours sit near in
// memory; every holder of per-grain data (GrainSet, the effects' private state, the loop's force
// record) applies the same Permutation, so that ids and everything keyed by them stay attached.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace bedshear {

struct Permutation {
  std::vector<std::int32_t> from;  // row k of the new order is row from[k] of the old
  std::vector<std::int32_t> to;    // row i of the old order is row to[i] of the new

  // From the new order's list of old rows (each row exactly once).
  static Permutation of(std::vector<std::int32_t> from) {
    Permutation p;
    p.to.resize(from.size());
    for (std::size_t k = 0; k < from.size(); ++k) p.to[from[k]] = static_cast<std::int32_t>(k);
    p.from = std::move(from);
    return p;
  }
  std::size_t size() const { return from.size(); }
  bool empty() const { return from.empty(); }
};

// v in the new order, rows of `width` entries (e.g. one per grain and wall). An array of another
// length is not per-grain state of these grains (not yet sized, or emptied) and is left alone.
template <class T>
void permute(std::vector<T>& v, const Permutation& p, std::size_t width = 1) {
  if (v.size() != p.size() * width || p.empty()) return;
  std::vector<T> out(v.size());
  for (std::size_t k = 0; k < p.size(); ++k)
    for (std::size_t c = 0; c < width; ++c)
      out[k * width + c] = v[static_cast<std::size_t>(p.from[k]) * width + c];
  v.swap(out);
}

// Row indices (e.g. a list of the grains near a wall) renamed into the new order.
inline void rename_rows(std::vector<std::int32_t>& rows, const Permutation& p) {
  for (std::int32_t& r : rows) r = p.to[static_cast<std::size_t>(r)];
}

// The order that sorts rows by id (outputs list grains by id, whatever order they are stored
// in); empty when they are sorted already.
inline Permutation id_order(const std::vector<std::int64_t>& id) {
  if (std::is_sorted(id.begin(), id.end())) return {};
  std::vector<std::int32_t> from(id.size());
  std::iota(from.begin(), from.end(), 0);
  std::sort(from.begin(), from.end(),
            [&](std::int32_t a, std::int32_t b) { return id[a] < id[b]; });
  return Permutation::of(std::move(from));
}

}  // namespace bedshear
