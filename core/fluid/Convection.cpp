#include "fluid/Convection.hpp"

namespace bedshear {

namespace {
using Idx = std::array<int, 3>;
}  // namespace

Convection::Convection(const MacOperators& ops) : n_(ops.lay.size) {
  const MacLayout& lay = ops.lay;
  const auto zero = static_cast<Index>(n_);  // the trailing zero of u_
  auto id = [zero](long f) { return f >= 0 ? static_cast<Index>(f) : zero; };
  for (int a = 0; a < 3; ++a) begin_[a] = static_cast<Eigen::Index>(lay.offset[a]);

  for (int a = 0; a < 3; ++a) {
    Centres& c = centres_[a];
    for (int k = 0; k < lay.n[2]; ++k)
      for (int j = 0; j < lay.n[1]; ++j)
        for (int i = 0; i < lay.n[0]; ++i) {
          Idx lo{i, j, k}, hi{i, j, k};
          hi[a] += 1;
          c.face_lo.push_back(id(lay.face(a, lo)));
          c.face_hi.push_back(id(lay.face(a, hi)));
        }
    for (std::size_t r = lay.offset[a]; r < lay.offset[a] + lay.block(a); ++r) {
      const Idx f = lay.where(a, r);
      Idx lo = f, hi = f;
      lo[a] = lay.wrap(a, f[a] - 1);
      hi[a] = lay.wrap(a, f[a]);
      c.cell_lo.push_back(static_cast<Index>(lay.cell(lo[0], lo[1], lo[2])));
      c.cell_hi.push_back(static_cast<Index>(lay.cell(hi[0], hi[1], hi[2])));
      c.inv_gap.push_back(1 / lay.centre_gap(a, f[a]));
    }
  }
  for (int b = 0; b < 3; ++b) {
    Edges& e = edges_[b];
    std::vector<Index> position(n_, -1);
    for (int a = 0; a < 3; ++a) {
      if (a == b) continue;
      for (std::size_t r = lay.offset[a]; r < lay.offset[a] + lay.block(a); ++r) {
        position[r] = static_cast<Index>(e.row.size());
        e.row.push_back(static_cast<Index>(r));
      }
    }
    for (const Index r : e.row) {
      const int a = r < static_cast<Index>(lay.offset[1])   ? 0
                    : r < static_cast<Index>(lay.offset[2]) ? 1
                                                            : 2;
      const Idx f = lay.where(a, static_cast<std::size_t>(r));
      Idx up = f, down = f, q0 = f, q1 = f;
      up[b] += 1;
      down[b] -= 1;
      q0[b] = q1[b] = f[b] + 1;  // the two b-faces at the +b edge, cells either side along a
      q0[a] = f[a] - 1;
      q1[a] = f[a];
      e.normal0.push_back(id(lay.face(b, q0)));
      e.normal1.push_back(id(lay.face(b, q1)));
      e.up.push_back(id(lay.face(a, up)));
      const long fd = lay.face(a, down);
      e.down.push_back(fd >= 0 ? position[static_cast<std::size_t>(fd)] : -1);
      e.inv_width.push_back(1 / lay.widths[b][static_cast<std::size_t>(f[b])]);
    }
    e.alpha.assign(e.row.size(), 1.0);
  }
  alpha_cells_ = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(lay.cells()));
  u_.assign(n_ + 1, 0.0);
}

void Convection::set_alpha(const Eigen::VectorXd& alpha_faces, const Eigen::VectorXd& alpha_cells) {
  alpha_cells_ = alpha_cells;
  std::vector<double> af(alpha_faces.begin(), alpha_faces.end());
  af.push_back(0.0);
  for (Edges& e : edges_)
    for (std::size_t q = 0; q < e.row.size(); ++q) {
      const auto r = static_cast<std::size_t>(e.row[q]), up = static_cast<std::size_t>(e.up[q]);
      e.alpha[q] = up < n_ ? 0.5 * (af[r] + af[up]) : af[r];  // at a wall the flux is zero
    }
}

void Convection::apply(const Eigen::VectorXd& u, Eigen::VectorXd& out) const {
  out.setZero(static_cast<Eigen::Index>(n_));
  std::copy(u.begin(), u.end(), u_.begin());
  const double* U = u_.data();
  for (const Edges& e : edges_) {
    const std::size_t m = e.row.size();
    flux_.resize(m);
    for (std::size_t q = 0; q < m; ++q)
      flux_[q] =
          e.alpha[q] * 0.25 * (U[e.normal0[q]] + U[e.normal1[q]]) * (U[e.row[q]] + U[e.up[q]]);
    for (std::size_t q = 0; q < m; ++q) {
      const double below = e.down[q] >= 0 ? flux_[static_cast<std::size_t>(e.down[q])] : 0.0;
      out[e.row[q]] += (flux_[q] - below) * e.inv_width[q];
    }
  }
  for (int a = 0; a < 3; ++a) {
    const Centres& c = centres_[a];
    cflux_.resize(c.face_lo.size());
    for (std::size_t q = 0; q < cflux_.size(); ++q) {
      const double uc = 0.5 * (U[c.face_lo[q]] + U[c.face_hi[q]]);
      cflux_[q] = alpha_cells_[static_cast<Eigen::Index>(q)] * uc * uc;
    }
    for (std::size_t r = 0; r < c.cell_lo.size(); ++r)
      out[begin_[a] + static_cast<Eigen::Index>(r)] +=
          (cflux_[static_cast<std::size_t>(c.cell_hi[r])] -
           cflux_[static_cast<std::size_t>(c.cell_lo[r])]) *
          c.inv_gap[r];
  }
}

}  // namespace bedshear
