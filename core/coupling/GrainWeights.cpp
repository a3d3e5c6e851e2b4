#include "coupling/GrainWeights.hpp"

#include <algorithm>
#include <functional>
#include <numeric>

namespace bedshear {

void GrainWeights::append(const std::vector<std::size_t>& cells, const std::vector<double>& w) {
  // Kernels that list each cell once in increasing order (the Gaussian's tensor product, the
  // centre cell) need no sort.
  if (std::adjacent_find(cells.begin(), cells.end(), std::greater_equal<>()) == cells.end()) {
    for (std::size_t o = 0; o < cells.size(); ++o)
      if (w[o] != 0.0) {
        cell.push_back(static_cast<CellIndex>(cells[o]));
        weight.push_back(w[o]);
      }
    start.push_back(cell.size());
    return;
  }
  // Sort by cell (ties keep their order) and merge repeats, so the result is deterministic.
  std::vector<std::size_t> order(cells.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cells[a] < cells[b]; });
  const std::size_t first = cell.size();
  for (std::size_t o : order) {
    if (w[o] == 0.0) continue;
    if (cell.size() > first && cell.back() == cells[o])
      weight.back() += w[o];
    else {
      cell.push_back(static_cast<CellIndex>(cells[o]));
      weight.push_back(w[o]);
    }
  }
  start.push_back(cell.size());
}

}  // namespace bedshear
