#include "fluid/Convection.hpp"

namespace bedshear {

namespace {
using Trip = Eigen::Triplet<double>;
using Idx = std::array<int, 3>;
}  // namespace

Convection::Convection(const MacOperators& ops) : n_(ops.lay.size) {
  const MacLayout& lay = ops.lay;
  const auto N = static_cast<Eigen::Index>(lay.size);
  const auto C = static_cast<Eigen::Index>(lay.cells());
  for (int a = 0; a < 3; ++a) {
    begin_[a] = static_cast<Eigen::Index>(lay.offset[a]);
    length_[a] = static_cast<Eigen::Index>(lay.block(a));
  }
  // b = a: the centres either side, and their difference over the gap (the gradient's rows).
  for (int a = 0; a < 3; ++a) {
    centre_[a] = ops.to_centres[a].middleCols(begin_[a], length_[a]);
    centre_diff_[a] = ops.G.middleRows(begin_[a], length_[a]);
  }
  // b != a: edges on the +b side of every unknown, indexed by the unknown.
  for (int b = 0; b < 3; ++b) {
    std::vector<Trip> tn, tl, td;
    for (int a = 0; a < 3; ++a) {
      if (a == b) continue;
      for (Eigen::Index r = begin_[a]; r < begin_[a] + length_[a]; ++r) {
        const Idx c = lay.where(a, static_cast<std::size_t>(r));
        Idx up = c, down = c;
        up[b] += 1;
        down[b] -= 1;
        const long fup = lay.face(a, up), fdown = lay.face(a, down);
        for (int s = -1; s <= 0; ++s) {  // the two b-faces at the edge, cells either side along a
          Idx q = c;
          q[b] = c[b] + 1;
          q[a] = c[a] + s;
          const long nb = lay.face(b, q);
          if (nb >= 0) tn.emplace_back(r, nb, 0.5);
        }
        tl.emplace_back(r, r, 0.5);
        if (fup >= 0) tl.emplace_back(r, fup, 0.5);
        const double w = lay.widths[b][static_cast<std::size_t>(c[b])];
        td.emplace_back(r, r, 1 / w);
        if (fdown >= 0) td.emplace_back(r, fdown, -1 / w);  // a wall below passes no flux
      }
    }
    for (auto* m : {&edge_normal_[b], &edge_along_[b], &edge_diff_[b]}) m->resize(N, N);
    edge_normal_[b].setFromTriplets(tn.begin(), tn.end());
    edge_along_[b].setFromTriplets(tl.begin(), tl.end());
    edge_diff_[b].setFromTriplets(td.begin(), td.end());
    alpha_edge_[b] = Eigen::VectorXd::Ones(N);
  }
  alpha_cells_ = Eigen::VectorXd::Ones(C);
}

void Convection::set_alpha(const Eigen::VectorXd& alpha_faces, const Eigen::VectorXd& alpha_cells) {
  alpha_cells_ = alpha_cells;
  for (int b = 0; b < 3; ++b) alpha_edge_[b] = edge_along_[b] * alpha_faces;
}

void Convection::apply(const Eigen::VectorXd& u, Eigen::VectorXd& out) const {
  out.setZero(static_cast<Eigen::Index>(n_));
  for (int b = 0; b < 3; ++b) {
    along_.noalias() = edge_along_[b] * u;
    flux_.noalias() = edge_normal_[b] * u;
    flux_.array() *= alpha_edge_[b].array() * along_.array();
    out.noalias() += edge_diff_[b] * flux_;
  }
  for (int a = 0; a < 3; ++a) {
    if (length_[a] == 0) continue;
    centre_u_.noalias() = centre_[a] * u.segment(begin_[a], length_[a]);
    centre_u_.array() = alpha_cells_.array() * centre_u_.array().square();
    out.segment(begin_[a], length_[a]).noalias() += centre_diff_[a] * centre_u_;
  }
}

}  // namespace bedshear
