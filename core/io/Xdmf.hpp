#pragma once
// The XDMF sidecar run.xmf over a run's snapshots, for ParaView and other XDMF readers: the
// grains as points (radius, velocity, species) and, when the run has a liquid, its fields as a
// rectilinear grid (3DRectMesh) on the cell edges stored in each snapshot (fluid/grid/x, y, z).
#include <string>
#include <vector>

#include "mesh/Grid.hpp"

namespace bedshear {

struct XdmfSnapshot {
  double time = 0;         // s
  int index = 0;           // file snapshots/NNNNNN.h5
  std::size_t grains = 0;  // how many grains it holds
};

// Writes `path` (through a temporary renamed into place). `grid` null: no liquid.
void write_xdmf_file(const std::string& path, const std::vector<XdmfSnapshot>& snapshots,
                     const Grid* grid);

}  // namespace bedshear
