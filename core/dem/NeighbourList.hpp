#pragma once
// Half Verlet neighbour list built from a cell list: pairs (i, j), j < i, whose gap is below the
// skin when built. A row's partners come before it, so a loop over the rows finds their data
// still in cache from their own rows (with j > i it would fetch them ahead). Cost is linear in the
// number of grains; it is rebuilt only when some grain has moved more than half the skin since the
// last build (then no contact can have been missed). Rows are stored CSR-like (row i:
// nbr[row_start[i] .. row_start[i+1])) and sorted by j, so per-pair data (contact history) can live
// in arrays aligned with `nbr`.
#include <cstdint>
#include <vector>

#include "grains/GrainSet.hpp"
#include "grains/Permutation.hpp"
#include "sim/Domain.hpp"

namespace bedshear {

// Minimum-image separation a - b along periodic axes. Positions are wrapped into the box, so one
// correction by L suffices (a branch, cheaper than rounding, which is a library call here).
struct PeriodicImage {
  double L[3] = {0, 0, 0}, half[3] = {0, 0, 0};  // 0 along non-periodic axes
  // Inline, so that in a loop the constants stay in registers.
  explicit PeriodicImage(const Domain& d) {
    for (int a = 0; a < 3; ++a)
      if (d.periodic[a]) {
        L[a] = d.hi[a] - d.lo[a];
        half[a] = 0.5 * L[a];
      }
  }
  PeriodicImage() = default;
  static void fold(double& s, double L, double half) {
    if (s > half)
      s -= L;
    else if (s < -half)
      s += L;
  }
  Vec3 operator()(const Vec3& a, const Vec3& b) const {
    Vec3 s = a - b;
    if (L[0] > 0) fold(s.x, L[0], half[0]);
    if (L[1] > 0) fold(s.y, L[1], half[1]);
    if (L[2] > 0) fold(s.z, L[2], half[2]);
    return s;
  }
  bool x_only() const { return L[0] > 0 && L[1] == 0 && L[2] == 0; }
};

// The same along x alone, the usual box: a loop over pairs that has a copy with this one skips
// the tests of the other axes.
struct PeriodicX {
  double L, half;
  explicit PeriodicX(const PeriodicImage& p) : L(p.L[0]), half(p.half[0]) {}
  Vec3 operator()(const Vec3& a, const Vec3& b) const {
    Vec3 s = a - b;
    PeriodicImage::fold(s.x, L, half);
    return s;
  }
};

// True when the grain counts differ or some grain is further than `dist` (minimum image: a
// periodic wrap is not a move) from where it was: the rebuild test of Verlet lists.
bool moved_more_than(const std::vector<Vec3>& x, const std::vector<Vec3>& x_then, const Domain& d,
                     double dist);

class NeighbourList {
 public:
  explicit NeighbourList(double skin) : skin_(skin) {}

  // Builds the list for the current positions.
  void build(const GrainSet& g, const Domain& d);
  // True when a grain moved more than skin/2 since the build (or the grain count changed).
  bool needs_rebuild(const GrainSet& g, const Domain& d) const;

  const std::vector<std::int32_t>& row_start() const { return row_start_; }
  const std::vector<std::int32_t>& nbr() const { return nbr_; }
  std::size_t pairs() const { return nbr_.size(); }
  long long builds() const { return builds_; }
  double skin() const { return skin_; }

  // The same pairs with the grains in a new order, as build() would list them at the positions
  // of the last build: rows renamed, each pair in the row of its later grain, rows sorted again.
  // slot_from[k]: the old slot of new slot k; flipped[k] = 1 when its two grains swapped roles
  // (the pair is now seen from the other grain: its vectors change sign).
  void permute(const Permutation& p, std::vector<std::int32_t>& slot_from,
               std::vector<std::int32_t>& flipped);

  // Exact state for checkpoints (the list order fixes the force summation order).
  const std::vector<Vec3>& built_positions() const { return x_built_; }
  void restore(std::vector<std::int32_t> row_start, std::vector<std::int32_t> nbr,
               std::vector<Vec3> x_built, long long builds);

 private:
  double skin_;
  long long builds_ = 0;
  std::vector<std::int32_t> row_start_, nbr_;
  std::vector<Vec3> x_built_;
  // Workspace reused between builds (no allocation in steady state).
  std::vector<std::int32_t> cell_of_, cell_start_, cell_items_;
};

}  // namespace bedshear
