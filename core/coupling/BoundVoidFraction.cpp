#include "coupling/BoundVoidFraction.hpp"

#include <algorithm>
#include <string>

#include "common/Error.hpp"

namespace bedshear {

std::vector<double> solid_volume(const GrainSet& g, const GrainWeights& w, std::size_t cells) {
  std::vector<double> s(cells, 0.0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double v = g.volume(i);
    for (std::size_t e = w.start[i]; e < w.start[i + 1]; ++e) s[w.cell[e]] += w.weight[e] * v;
  }
  return s;
}

namespace {

using Row = std::vector<std::pair<std::size_t, double>>;  // (cell, share of its solid)

// The cells at grid distance exactly r from c (|di| + |dj| + |dk| = r; periodic sides wrap,
// walls end the grid), each listed once.
class Shells {
 public:
  explicit Shells(const Grid& grid) : g_(grid), stamp_(grid.cells(), 0) {}
  const std::vector<std::size_t>& at(std::size_t c, int r) {
    out_.clear();
    ++mark_;
    const int nx = g_.nx, ny = g_.ny;
    const int i = static_cast<int>(c % static_cast<std::size_t>(nx));
    const int j =
        static_cast<int>((c / static_cast<std::size_t>(nx)) % static_cast<std::size_t>(ny));
    const int k = static_cast<int>(c / (static_cast<std::size_t>(nx) * ny));
    auto add = [&](int a, int b, int d) {
      if (g_.periodic_x) a = (a % nx + nx) % nx;
      if (g_.periodic_y) b = (b % ny + ny) % ny;
      if (a < 0 || a >= nx || b < 0 || b >= ny || d < 0 || d >= g_.nz) return;
      const std::size_t m = g_.index(a, b, d);
      if (m == c || stamp_[m] == mark_) return;
      stamp_[m] = mark_;
      out_.push_back(m);
    };
    for (int dk = -r; dk <= r; ++dk) {
      const int rj = r - std::abs(dk);
      for (int dj = -rj; dj <= rj; ++dj) {
        const int di = rj - std::abs(dj);
        add(i + di, j + dj, k + dk);
        if (di != 0) add(i - di, j + dj, k + dk);
      }
    }
    return out_;
  }

 private:
  const Grid& g_;
  std::vector<unsigned> stamp_;
  unsigned mark_ = 0;
  std::vector<std::size_t> out_;
};

// Moves the excess of every over-full cell straight into the free room nearest to it: ring by
// ring of grid distance, each donor asks the cells of its ring for its excess in proportion to
// their room, and a cell asked for more than it has grants each donor the same fraction. Returns
// for each donor cell where its solid ends (its own share first).
std::vector<std::pair<std::size_t, Row>> plan(const Grid& grid, const std::vector<double>& cap,
                                              const std::vector<double>& solid, double& moved) {
  const std::size_t n = solid.size();
  struct Donor {
    std::size_t cell;
    double excess;
    Row to;  // (cell, volume)
  };
  std::vector<Donor> donors;
  std::vector<double> room(n, 0.0);
  for (std::size_t c = 0; c < n; ++c) {
    if (solid[c] > cap[c] * (1 + 1e-12))
      donors.push_back({c, solid[c] - cap[c], {}});
    else
      room[c] = cap[c] - solid[c];
  }
  Shells shells(grid);
  std::vector<double> asked(n, 0.0);
  struct Ask {
    std::size_t donor, cell;
    double volume;
  };
  std::vector<Ask> asks;
  const int reach = grid.nx + grid.ny + grid.nz;
  std::vector<std::size_t> open(donors.size());
  for (std::size_t d = 0; d < donors.size(); ++d) open[d] = d;
  for (int r = 1; !open.empty(); ++r) {
    if (r > reach)
      throw NumericalError("void fraction: no free room left for the excess solid volume");
    for (;;) {  // a ring until its room is used or its donors are placed
      asks.clear();
      for (std::size_t d : open) {
        const auto& ring = shells.at(donors[d].cell, r);
        double total = 0;
        for (std::size_t m : ring) total += room[m];
        if (!(total > 0)) continue;
        const double want = std::min(donors[d].excess, total);
        for (std::size_t m : ring)
          if (room[m] > 0) {
            asks.push_back({d, m, want * room[m] / total});
            asked[m] += asks.back().volume;
          }
      }
      if (asks.empty()) break;
      for (Ask& a : asks)
        if (asked[a.cell] > room[a.cell]) a.volume *= room[a.cell] / asked[a.cell];
      for (const Ask& a : asks) asked[a.cell] = 0;
      // Each pass places every donor, uses all the room of its ring, or fills a cell of it.
      for (const Ask& a : asks) {
        Donor& d = donors[a.donor];
        const double v = std::min(a.volume, d.excess);
        d.excess -= v;
        room[a.cell] -= v;
        if (room[a.cell] <= 1e-14 * cap[a.cell]) room[a.cell] = 0;
        d.to.push_back({a.cell, v});
      }
      std::erase_if(open,
                    [&](std::size_t d) { return donors[d].excess <= 1e-13 * cap[donors[d].cell]; });
    }
  }
  std::vector<std::pair<std::size_t, Row>> rows;
  rows.reserve(donors.size());
  for (Donor& d : donors) {
    const double s = solid[d.cell];
    double out = 0;
    Row row;
    std::sort(d.to.begin(), d.to.end());
    for (const auto& [m, v] : d.to) {
      if (!row.empty() && row.back().first == m)
        row.back().second += v / s;
      else
        row.push_back({m, v / s});
      out += v;
    }
    row.insert(row.begin(), {d.cell, 1 - out / s});
    moved += out;
    rows.emplace_back(d.cell, std::move(row));
  }
  return rows;
}

}  // namespace

BoundReport bound_void_fraction(const Grid& grid, const GrainSet& g,
                                const std::vector<double>& cell_volume, double alpha_min,
                                GrainWeights& w, GrainWeights& scratch,
                                std::vector<double>& solid) {
  BoundReport report;
  report.entries_in = report.entries = w.cell.size();
  const std::size_t n = grid.cells();
  std::vector<double> cap(n);
  double total_cap = 0, total_solid = 0;
  for (std::size_t c = 0; c < n; ++c) total_cap += cap[c] = (1 - alpha_min) * cell_volume[c];
  for (std::size_t i = 0; i < g.size(); ++i) total_solid += g.volume(i);
  if (total_solid > total_cap)
    throw NumericalError("void fraction: the grains fill " + std::to_string(total_solid) +
                         " m^3, more than (1 - alpha_min) of the grid (" +
                         std::to_string(total_cap) + " m^3); lower void_fraction.alpha_min");

  // 1. Plan on the cell field alone, then 2. map each grain's weights through it once: a
  // grain's share in an over-full cell moves as the cell's solid does, so every grain's weights
  // still sum to 1 and define the bounded alpha exactly.
  solid = solid_volume(g, w, n);
  const std::vector<std::pair<std::size_t, Row>> rows = plan(grid, cap, solid, report.moved);
  if (rows.empty()) return report;
  report.sweeps = 1;
  std::vector<int> row_of(n, -1);
  for (std::size_t r = 0; r < rows.size(); ++r) row_of[rows[r].first] = static_cast<int>(r);
  // Grains with no share in a donor cell keep their weights as they are; the others merge the
  // rows of their cells on a dense accumulator (cells in increasing order, as the kernels give).
  GrainWeights& out = scratch;
  out.clear();
  out.cell.reserve(w.cell.size());
  out.weight.reserve(w.weight.size());
  std::vector<double> acc(n, 0.0);
  std::vector<char> seen(n, 0);
  std::vector<std::size_t> touched;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const std::size_t b = w.start[i], e = w.start[i + 1];
    bool moves = false;
    for (std::size_t q = b; q < e; ++q) moves = moves || row_of[w.cell[q]] >= 0;
    if (!moves) {
      out.cell.insert(out.cell.end(), w.cell.begin() + static_cast<long>(b),
                      w.cell.begin() + static_cast<long>(e));
      out.weight.insert(out.weight.end(), w.weight.begin() + static_cast<long>(b),
                        w.weight.begin() + static_cast<long>(e));
      out.start.push_back(out.cell.size());
      continue;
    }
    touched.clear();
    auto add = [&](std::size_t m, double v) {
      if (!seen[m]) touched.push_back(m);
      seen[m] = 1;
      acc[m] += v;
    };
    for (std::size_t q = b; q < e; ++q) {
      const int r = row_of[w.cell[q]];
      if (r < 0) {
        add(w.cell[q], w.weight[q]);
        continue;
      }
      for (const auto& [m, f] : rows[static_cast<std::size_t>(r)].second) add(m, w.weight[q] * f);
    }
    std::sort(touched.begin(), touched.end());
    for (std::size_t m : touched) {
      out.cell.push_back(static_cast<GrainWeights::CellIndex>(m));
      out.weight.push_back(acc[m]);
      acc[m] = 0.0;
      seen[m] = 0;
    }
    out.start.push_back(out.cell.size());
  }
  report.entries = out.cell.size();
  std::swap(w, out);
  solid = solid_volume(g, w, n);
  return report;
}

BoundReport bound_void_fraction(const Grid& grid, const GrainSet& g,
                                const std::vector<double>& cell_volume, double alpha_min,
                                GrainWeights& w) {
  GrainWeights scratch;
  std::vector<double> solid;
  return bound_void_fraction(grid, g, cell_volume, alpha_min, w, scratch, solid);
}

}  // namespace bedshear
