#include "coupling/VoidFractionCentre.hpp"

namespace bedshear {

void VoidFractionCentre::weights(const Grid& grid, const GrainSet& g, GrainWeights& out) const {
  out.clear();
  out.cell.reserve(g.size());
  out.weight.reserve(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    const auto c = grid.locate(g.position[i]);
    out.cell.push_back(static_cast<GrainWeights::CellIndex>(grid.index(c[0], c[1], c[2])));
    out.weight.push_back(1.0);
    out.start.push_back(out.cell.size());
  }
}

}  // namespace bedshear
