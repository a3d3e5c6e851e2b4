#pragma once
// Staggered (MAC) layout on a Grid: pressure at cell centres, each velocity component a on the
// faces normal to a. Unknowns are the interior (and periodic) faces; wall faces carry zero normal
// velocity and are not unknowns. Each component block is stored x-fastest, so a block is an
// nx x (lines) column-major matrix: the periodic-x mode solver relies on it.
#include <array>
#include <cstddef>
#include <vector>

#include "mesh/Grid.hpp"

namespace bedshear {

struct MacLayout {
  Grid grid;
  std::array<int, 3> n{};                     // cells per direction
  std::array<bool, 3> periodic{};             // x always; y as the grid says; z never
  std::array<std::vector<double>, 3> faces;   // n+1 face positions per direction
  std::array<std::vector<double>, 3> widths;  // n cell widths per direction
  std::array<std::array<int, 3>, 3> dims{};   // unknowns per direction of each component
  std::array<std::size_t, 3> offset{};        // first unknown of each component block
  std::size_t size = 0;                       // all velocity unknowns

  explicit MacLayout(const Grid& g);

  std::size_t cells() const { return grid.cells(); }
  std::size_t cell(int i, int j, int k) const { return grid.index(i, j, k); }
  // Lines of a component block: (unknowns of the block) / nx.
  std::size_t lines(int a) const { return static_cast<std::size_t>(dims[a][1]) * dims[a][2]; }
  std::size_t block(int a) const { return static_cast<std::size_t>(dims[a][0]) * lines(a); }

  // Unknown of component a whose face index along a is s (0..n[a]) and whose cell indices along
  // the other directions are taken from c; -1 on a wall face. Periodic indices wrap.
  long face(int a, std::array<int, 3> c) const;
  // Physical index triple (face index along a) of unknown u of component a.
  std::array<int, 3> where(int a, std::size_t u) const;
  // Distance between the cell centres either side of face s along direction d (half a cell at a
  // wall face, where the wall is the neighbour).
  double centre_gap(int d, int s) const;
  double centre(int d, int c) const { return 0.5 * (faces[d][c] + faces[d][c + 1]); }
  int wrap(int d, int c) const;
  // Face area normal to a times the centre gap across it: the MAC control volume of the unknown.
  double face_area(int a, const std::array<int, 3>& c) const;
  double face_volume(int a, const std::array<int, 3>& c) const;
};

}  // namespace bedshear
