#include "coupling/CouplingState.hpp"

#include <limits>

#include "common/Error.hpp"
#include "coupling/BoundVoidFraction.hpp"
#include "coupling/VoidFractionCentre.hpp"

namespace bedshear {

CouplingState& coupling_state(System& sys) {
  if (!sys.coupling) sys.coupling = std::make_shared<CouplingState>();
  return *sys.coupling;
}

const std::vector<double>& cell_volumes(System& sys) {
  CouplingState& s = coupling_state(sys);
  if (!sys.fluid) throw Error("coupling: no fluid in the system");
  const Grid& grid = sys.fluid->grid;
  if (s.cell_volume.size() != grid.cells()) {
    s.cell_volume.resize(grid.cells());
    s.cell_inverse_volume.resize(grid.cells());
    for (int k = 0; k < grid.nz; ++k)
      for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i) {
          const std::size_t c = grid.index(i, j, k);
          s.cell_volume[c] = grid.volume(k);
          s.cell_inverse_volume[c] = 1.0 / s.cell_volume[c];
        }
  }
  return s.cell_volume;
}

const std::vector<double>& cell_inverse_volumes(System& sys) {
  cell_volumes(sys);
  return coupling_state(sys).cell_inverse_volume;
}

const GrainWeights& grain_weights(System& sys) {
  CouplingState& s = coupling_state(sys);
  if (!sys.fluid) throw Error("coupling: no fluid in the system");
  if (s.weights_step == sys.clock.step && s.weights_ids == sys.grains.id &&
      s.weights.grains() == sys.grains.size())
    return s.weights;
  const Grid& grid = sys.fluid->grid;
  // Scenes are refused such grids at fluid.cells; this guards grids built otherwise.
  if (grid.cells() > std::numeric_limits<GrainWeights::CellIndex>::max())
    throw Error("coupling: the kernel weights index cells in 32 bits; the grid has more cells");
  if (s.kernel)
    s.kernel->weights(grid, sys.grains, s.weights);
  else
    VoidFractionCentre().weights(grid, sys.grains, s.weights);
  const bool bounded = s.bound && s.alpha_min > 0;
  if (bounded)
    s.bound_report = bound_void_fraction(grid, sys.grains, cell_volumes(sys), s.alpha_min,
                                         s.weights, s.bound_scratch, s.solid);
  s.weights.set_inverse_volumes(cell_inverse_volumes(sys));
  s.weights_step = sys.clock.step;
  s.weights_ids = sys.grains.id;
  ++s.weights_version;
  if (bounded) s.solid_version = s.weights_version;
  return s.weights;
}

const std::vector<double>& solid_in_cells(System& sys) {
  const GrainWeights& w = grain_weights(sys);
  CouplingState& s = coupling_state(sys);
  if (s.solid_version != s.weights_version) {
    s.solid = solid_volume(sys.grains, w, sys.fluid->grid.cells());
    s.solid_version = s.weights_version;
  }
  return s.solid;
}

const std::vector<Vec3>& fluid_at_grains(System& sys, GrainSamples::Field field) {
  const GrainWeights& w = grain_weights(sys);
  CouplingState& s = coupling_state(sys);
  return s.samples.at(w, s.weights_version, *sys.fluid, field);
}

}  // namespace bedshear
