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

// Distinct face neighbours of cell c (periodic sides wrap, walls have none), never c itself.
void neighbours(const Grid& grid, std::size_t c, std::vector<std::size_t>& out) {
  out.clear();
  const int nx = grid.nx, ny = grid.ny;
  const int i = static_cast<int>(c % static_cast<std::size_t>(nx));
  const int j = static_cast<int>((c / static_cast<std::size_t>(nx)) % static_cast<std::size_t>(ny));
  const int k = static_cast<int>(c / (static_cast<std::size_t>(nx) * ny));
  auto add = [&](int a, int b, int d) {
    if (grid.periodic_x) a = (a % nx + nx) % nx;
    if (grid.periodic_y) b = (b % ny + ny) % ny;
    if (a < 0 || a >= nx || b < 0 || b >= ny || d < 0 || d >= grid.nz) return;
    const std::size_t n = grid.index(a, b, d);
    if (n != c && std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  };
  add(i - 1, j, k);
  add(i + 1, j, k);
  add(i, j - 1, k);
  add(i, j + 1, k);
  add(i, j, k - 1);
  add(i, j, k + 1);
}

}  // namespace

BoundReport bound_void_fraction(const Grid& grid, const GrainSet& g,
                                const std::vector<double>& cell_volume, double alpha_min,
                                GrainWeights& w) {
  BoundReport report;
  const std::size_t n = grid.cells();
  std::vector<double> cap(n);
  double total_cap = 0, total_solid = 0;
  for (std::size_t c = 0; c < n; ++c) total_cap += cap[c] = (1 - alpha_min) * cell_volume[c];
  for (std::size_t i = 0; i < g.size(); ++i) total_solid += g.volume(i);
  if (total_solid > total_cap)
    throw NumericalError("void fraction: the grains fill " + std::to_string(total_solid) +
                         " m^3, more than (1 - alpha_min) of the grid (" +
                         std::to_string(total_cap) + " m^3); lower void_fraction.alpha_min");
  constexpr int max_sweeps = 500;
  std::vector<std::size_t> nb;
  std::vector<double> keep(n);                                       // fraction a donor keeps
  std::vector<std::vector<std::pair<std::size_t, double>>> give(n);  // (neighbour, fraction)
  std::vector<int> donor_neighbours(n);
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    const std::vector<double> solid = solid_volume(g, w, n);
    std::vector<std::size_t> donors;
    for (std::size_t c = 0; c < n; ++c)
      if (solid[c] > cap[c] * (1 + 1e-12)) donors.push_back(c);
    if (donors.empty()) return report;
    std::fill(donor_neighbours.begin(), donor_neighbours.end(), 0);
    std::vector<char> is_donor(n, 0);
    for (std::size_t c : donors) is_donor[c] = 1;
    for (std::size_t c : donors) {
      neighbours(grid, c, nb);
      for (std::size_t m : nb) ++donor_neighbours[m];
    }
    std::fill(keep.begin(), keep.end(), 1.0);
    for (std::size_t c : donors) {
      give[c].clear();
      neighbours(grid, c, nb);
      if (nb.empty())
        throw NumericalError(
            "void fraction: an over-full cell has no neighbour to take its excess");
      const double excess = solid[c] - cap[c];
      double room = 0;
      for (std::size_t m : nb)
        if (!is_donor[m]) room += std::max(0.0, cap[m] - solid[m]) / donor_neighbours[m];
      std::vector<double> amount(nb.size(), 0.0);
      if (room >= excess) {
        for (std::size_t q = 0; q < nb.size(); ++q)
          if (!is_donor[nb[q]])
            amount[q] = excess *
                        (std::max(0.0, cap[nb[q]] - solid[nb[q]]) / donor_neighbours[nb[q]]) / room;
      } else {
        const double rest = (excess - room) / static_cast<double>(nb.size());
        for (std::size_t q = 0; q < nb.size(); ++q) {
          amount[q] = rest;
          if (!is_donor[nb[q]])
            amount[q] += std::max(0.0, cap[nb[q]] - solid[nb[q]]) / donor_neighbours[nb[q]];
        }
      }
      keep[c] = 1 - excess / solid[c];
      for (std::size_t q = 0; q < nb.size(); ++q)
        if (amount[q] > 0) give[c].push_back({nb[q], amount[q] / solid[c]});
      report.moved += excess;
    }
    // Apply the same move to every grain's weights.
    GrainWeights next;
    next.cell.reserve(w.cell.size());
    next.weight.reserve(w.weight.size());
    std::vector<std::size_t> cells;
    std::vector<double> ws;
    for (std::size_t i = 0; i < g.size(); ++i) {
      cells.clear();
      ws.clear();
      for (std::size_t e = w.start[i]; e < w.start[i + 1]; ++e) {
        const std::size_t c = w.cell[e];
        cells.push_back(c);
        ws.push_back(w.weight[e] * keep[c]);
        if (keep[c] < 1)
          for (const auto& [m, f] : give[c]) {
            cells.push_back(m);
            ws.push_back(w.weight[e] * f);
          }
      }
      next.append(cells, ws);
    }
    w = std::move(next);
    ++report.sweeps;
  }
  throw NumericalError("void fraction: the bound alpha >= alpha_min was not reached in " +
                       std::to_string(max_sweeps) + " sweeps; lower void_fraction.alpha_min");
}

}  // namespace bedshear
