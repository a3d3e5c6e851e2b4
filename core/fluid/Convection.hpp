#pragma once
// Convection in divergence form, div(alpha u u), on the staggered grid (the paper's Eq. 6 writes
// it so): for each velocity unknown u_a, the sum over its MAC control volume's sides of the flux
// (alpha u_b) u_a, each flux shared by the two control volumes either side of it. The sum over
// all unknowns of V * div(alpha u u) therefore telescopes: convection moves momentum, it does not
// make any (to round-off, in periodic directions; the walls pass no flux since u_b = 0 on them).
//   b = a: flux alpha_c u_c^2 at the cell centres either side (u_c the mean of the two faces);
//   b != a: flux at the edges, u_b the mean of the two b-faces there, u_a the mean of the two
//           a-faces, alpha the mean of their face void fractions.
// Evaluated with precomputed neighbour lists (it runs at every explicit stage); a missing
// neighbour (a wall) points at a trailing zero.
#include <array>
#include <cstdint>
#include <vector>

#include "fluid/MacOperators.hpp"

namespace bedshear {

class Convection {
 public:
  explicit Convection(const MacOperators& ops);

  // Void fractions held during a step (faces as the solver uses them, and cells).
  void set_alpha(const Eigen::VectorXd& alpha_faces, const Eigen::VectorXd& alpha_cells);
  // out = div(alpha u u) at every unknown, per unit control volume.
  void apply(const Eigen::VectorXd& u, Eigen::VectorXd& out) const;

 private:
  using Index = std::int32_t;
  struct Edges {  // one direction b: the rows of the components a != b
    std::vector<Index> row, normal0, normal1, up, down;  // down: position in `row`, or -1
    std::vector<double> inv_width;
    std::vector<double> alpha;  // at each edge
  };
  struct Centres {                        // one component a: its cells either side
    std::vector<Index> face_lo, face_hi;  // the a-faces of each cell
    std::vector<Index> cell_lo, cell_hi;  // the cells of each unknown of the block
    std::vector<double> inv_gap;
  };
  std::size_t n_ = 0;
  std::array<Eigen::Index, 3> begin_{};
  std::array<Edges, 3> edges_;
  std::array<Centres, 3> centres_;
  Eigen::VectorXd alpha_cells_;
  mutable std::vector<double> u_, flux_, cflux_;  // u with a trailing zero; fluxes
};

}  // namespace bedshear
