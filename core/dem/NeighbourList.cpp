#include "dem/NeighbourList.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/CellIndex.hpp"
#include "common/Error.hpp"

namespace bedshear {

void NeighbourList::build(const GrainSet& g, const Domain& d) {
  const std::size_t n = g.size();
  const PeriodicImage image(d);
  double r_max = 0;
  for (double r : g.radius) r_max = std::max(r_max, r);
  const double cut = 2 * r_max + skin_;

  // Cells at least `cut` wide, coarsened if the box is huge compared with the grain count.
  int nc[3];
  double width[3];
  const Vec3 L = d.size();
  for (int a = 0; a < 3; ++a) {
    if (d.periodic[a] && L[a] < 2 * cut)
      throw InputError("[domain] key 'size'",
                       fmt::format("the periodic side {} = {:g} m is shorter than two neighbour "
                                   "cut-offs, 2 x (largest diameter {:g} m + skin {:g} m) = {:g} m",
                                   "xyz"[a], L[a], 2 * r_max, skin_, 2 * cut),
                       fmt::format("make size along {} at least {:g} m, or the grains smaller",
                                   "xyz"[a], 2 * cut));
    // At most 2^20 a side before the reduction below (which brings them to ~8 per grain).
    nc[a] = clamped_count(std::floor(L[a] / cut), 1 << 20);
  }
  while (static_cast<double>(nc[0]) * nc[1] * nc[2] > 8.0 * static_cast<double>(n) + 1000)
    for (int a = 0; a < 3; ++a) nc[a] = std::max(1, nc[a] / 2);
  for (int a = 0; a < 3; ++a) width[a] = L[a] / nc[a];
  const std::size_t ncell = static_cast<std::size_t>(nc[0]) * nc[1] * nc[2];

  auto coord = [&](double x, int a) {
    // Grains pushed slightly out of a wall: the boundary cell.
    return clamped_cell((x - d.lo[a]) / width[a], nc[a]);
  };
  cell_of_.resize(n);
  cell_start_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = g.position[i];
    const int c = coord(x.x, 0) + nc[0] * (coord(x.y, 1) + nc[1] * coord(x.z, 2));
    cell_of_[i] = c;
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  {
    std::vector<std::int32_t>& fill = row_start_;  // reused as a cursor before rows are built
    fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      cell_items_[fill[cell_of_[i]]++] = static_cast<std::int32_t>(i);
  }

  row_start_.assign(n + 1, 0);
  nbr_.clear();
  int stencil[27];
  for (std::size_t i = 0; i < n; ++i) {
    row_start_[i] = static_cast<std::int32_t>(nbr_.size());
    const int c = cell_of_[i];
    const int cx = c % nc[0], cy = (c / nc[0]) % nc[1], cz = c / (nc[0] * nc[1]);
    int ns = 0;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int q[3] = {cx + dx, cy + dy, cz + dz};
          bool ok = true;
          for (int a = 0; a < 3; ++a) {
            if (q[a] >= 0 && q[a] < nc[a]) continue;
            if (!d.periodic[a])
              ok = false;
            else
              q[a] = (q[a] + nc[a]) % nc[a];
          }
          if (!ok) continue;
          const int id = q[0] + nc[0] * (q[1] + nc[1] * q[2]);
          if (std::find(stencil, stencil + ns, id) == stencil + ns) stencil[ns++] = id;
        }
    const Vec3 xi = g.position[i];
    const double ri = g.radius[i] + skin_;
    for (int s = 0; s < ns; ++s)
      for (int k = cell_start_[stencil[s]]; k < cell_start_[stencil[s] + 1]; ++k) {
        const std::int32_t j = cell_items_[k];
        if (j >= static_cast<std::int32_t>(i)) continue;
        const double rc = ri + g.radius[j];
        if (norm2(image(xi, g.position[j])) < rc * rc) nbr_.push_back(j);
      }
    std::sort(nbr_.begin() + row_start_[i], nbr_.end());
  }
  row_start_[n] = static_cast<std::int32_t>(nbr_.size());
  x_built_.assign(g.position.begin(), g.position.end());
  ++builds_;
}

void NeighbourList::permute(const Permutation& p, std::vector<std::int32_t>& slot_from,
                            std::vector<std::int32_t>& flipped) {
  const std::size_t n = row_start_.size() - 1, m = nbr_.size();
  // Per old slot: its new row and column, whether the roles swap; then a counting sort by row.
  std::vector<std::int32_t> row(m), col(m), swap(m);
  std::vector<std::int32_t> start(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = row_start_[i]; k < row_start_[i + 1]; ++k) {
      const std::int32_t a = p.to[i], b = p.to[nbr_[k]];
      row[k] = std::max(a, b);
      col[k] = std::min(a, b);
      swap[k] = a < b ? 1 : 0;
      ++start[row[k] + 1];
    }
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  slot_from.resize(m);
  {
    std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < m; ++k) slot_from[fill[row[k]]++] = static_cast<std::int32_t>(k);
  }
  flipped.resize(m);
  for (std::size_t i = 0; i < n; ++i) {
    std::sort(slot_from.begin() + start[i], slot_from.begin() + start[i + 1],
              [&](std::int32_t a, std::int32_t b) { return col[a] < col[b]; });
    for (int k = start[i]; k < start[i + 1]; ++k) {
      nbr_[k] = col[slot_from[k]];
      flipped[k] = swap[slot_from[k]];
    }
  }
  row_start_ = std::move(start);
  bedshear::permute(x_built_, p);
}

bool moved_more_than(const std::vector<Vec3>& x, const std::vector<Vec3>& x_then, const Domain& d,
                     double dist) {
  if (x.size() != x_then.size()) return true;
  const PeriodicImage image(d);
  const double lim = dist * dist;
  // Counted over every grain, without an early exit: a loop with no branch is faster than one
  // that can stop, since in almost every step no grain has moved that far.
  std::size_t far = 0;
  for (std::size_t i = 0; i < x.size(); ++i) far += norm2(image(x[i], x_then[i])) > lim;
  return far > 0;
}

bool NeighbourList::needs_rebuild(const GrainSet& g, const Domain& d) const {
  return moved_more_than(g.position, x_built_, d, 0.5 * skin_);
}

void NeighbourList::restore(std::vector<std::int32_t> row_start, std::vector<std::int32_t> nbr,
                            std::vector<Vec3> x_built, long long builds) {
  // A crafted checkpoint must not index outside the arrays: rows in order, neighbours that exist.
  const std::size_t n = x_built.size();
  bool ok = row_start.size() == n + 1 && row_start.front() == 0 &&
            static_cast<std::size_t>(row_start.back()) == nbr.size();
  for (std::size_t i = 0; ok && i < n; ++i) ok = row_start[i] <= row_start[i + 1];
  for (std::size_t k = 0; ok && k < nbr.size(); ++k)
    ok = nbr[k] >= 0 && static_cast<std::size_t>(nbr[k]) < n;
  if (!ok)
    throw InputError("contacts/list_row_start, list_nbr",
                     "the saved neighbour list is inconsistent",
                     "restart from a checkpoint written by a run of this scene");
  row_start_ = std::move(row_start);
  nbr_ = std::move(nbr);
  x_built_ = std::move(x_built);
  builds_ = builds;
}

}  // namespace bedshear
