#include "fluid/MacOperators.hpp"

namespace bedshear {

namespace {
using Trip = Eigen::Triplet<double>;
using Idx = std::array<int, 3>;

SpMat assemble(Eigen::Index rows, Eigen::Index cols, const std::vector<Trip>& t) {
  SpMat m(rows, cols);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}
}  // namespace

MacOperators::MacOperators(const Grid& g) : lay(g) {
  const auto N = static_cast<Eigen::Index>(lay.size);
  const auto C = static_cast<Eigen::Index>(lay.cells());
  volume.resize(N);
  lid_K = Eigen::VectorXd::Zero(N);
  std::vector<Trip> tk, tg, tf;
  std::array<std::vector<Trip>, 3> ti, td;
  for (auto& v : lid_D) v = Eigen::VectorXd::Zero(N);

  for (int a = 0; a < 3; ++a) {
    for (std::size_t u = lay.offset[a]; u < lay.offset[a] + lay.block(a); ++u) {
      const auto f = static_cast<Eigen::Index>(u);
      const Idx c = lay.where(a, u);
      double ext[3];
      for (int d = 0; d < 3; ++d) ext[d] = d == a ? lay.centre_gap(a, c[a]) : lay.widths[d][c[d]];
      volume[f] = ext[0] * ext[1] * ext[2];

      for (int d = 0; d < 3; ++d) {
        const double area = volume[f] / ext[d];
        for (int side = -1; side <= 1; side += 2) {
          Idx cn = c;
          cn[d] += side;
          const long nb = lay.face(a, cn);
          double dist;
          if (d == a)
            dist = lay.widths[a][lay.wrap(a, side > 0 ? c[a] : c[a] - 1)];
          else
            dist = lay.centre_gap(d, side > 0 ? c[d] + 1 : c[d]);
          const double coef = area / dist;
          tk.emplace_back(f, f, coef);
          if (nb >= 0)
            tk.emplace_back(f, nb, -coef);
          else if (a == 0 && d == 2 && side > 0)
            lid_K[f] += coef;  // the lid moves in x
        }
      }

      // Gradient and face averaging: the cells below (c[a] - 1) and above (c[a]) the face.
      Idx lo = c, hi = c;
      lo[a] = lay.wrap(a, c[a] - 1);
      hi[a] = lay.wrap(a, c[a]);
      const auto clo = static_cast<Eigen::Index>(lay.cell(lo[0], lo[1], lo[2]));
      const auto chi = static_cast<Eigen::Index>(lay.cell(hi[0], hi[1], hi[2]));
      const double gap = lay.centre_gap(a, c[a]);
      tg.emplace_back(f, chi, 1 / gap);
      tg.emplace_back(f, clo, -1 / gap);
      tf.emplace_back(f, clo, 0.5);
      tf.emplace_back(f, chi, 0.5);

      // Convection: advecting velocities and central derivatives with mirrored wall ghosts.
      for (int b = 0; b < 3; ++b) {
        if (b == a) {
          ti[b].emplace_back(f, f, 1.0);
          Idx cp = c, cm = c;
          cp[a] += 1;
          cm[a] -= 1;
          const double dist =
              lay.widths[a][lay.wrap(a, c[a])] + lay.widths[a][lay.wrap(a, c[a] - 1)];
          const long np = lay.face(a, cp), nm = lay.face(a, cm);
          if (np >= 0) td[b].emplace_back(f, np, 1 / dist);
          if (nm >= 0) td[b].emplace_back(f, nm, -1 / dist);
          continue;
        }
        for (int fb = 0; fb <= 1; ++fb)
          for (int ca = -1; ca <= 0; ++ca) {
            Idx q = c;
            q[b] = c[b] + fb;
            q[a] = c[a] + ca;
            const long nb = lay.face(b, q);
            if (nb >= 0) ti[b].emplace_back(f, nb, 0.25);
          }
        Idx cp = c, cm = c;
        cp[b] += 1;
        cm[b] -= 1;
        const long np = lay.face(a, cp), nm = lay.face(a, cm);
        const double dp = lay.centre_gap(b, c[b] + 1) * (np >= 0 ? 1 : 2);
        const double dm = lay.centre_gap(b, c[b]) * (nm >= 0 ? 1 : 2);
        const double dist = dp + dm;
        if (np >= 0)
          td[b].emplace_back(f, np, 1 / dist);
        else {
          td[b].emplace_back(f, f, -1 / dist);  // ghost 2 w - u
          if (a == 0 && b == 2) lid_D[b][f] += 2 / dist;
        }
        if (nm >= 0)
          td[b].emplace_back(f, nm, -1 / dist);
        else
          td[b].emplace_back(f, f, 1 / dist);  // the bottom and side walls are at rest
      }
    }
  }
  K = assemble(N, N, tk);
  G = assemble(N, C, tg);
  to_faces = assemble(N, C, tf);
  for (int b = 0; b < 3; ++b) {
    advecting[b] = assemble(N, N, ti[b]);
    derivative[b] = assemble(N, N, td[b]);
  }

  // Divergence from the gradient: D = -G^T V.
  cell_volume.resize(C);
  for (int k = 0; k < lay.n[2]; ++k)
    for (int j = 0; j < lay.n[1]; ++j)
      for (int i = 0; i < lay.n[0]; ++i)
        cell_volume[static_cast<Eigen::Index>(lay.cell(i, j, k))] = g.volume(k);
  D = -(SpMat(G.transpose()) * volume.asDiagonal());
  D.prune(0.0);

  // Face values to centres: half of each face (a wall face holds zero normal velocity); for
  // gradients the wall face is missing, so the other face counts whole.
  for (int a = 0; a < 3; ++a) {
    std::vector<Trip> tc, tgc;
    for (int k = 0; k < lay.n[2]; ++k)
      for (int j = 0; j < lay.n[1]; ++j)
        for (int i = 0; i < lay.n[0]; ++i) {
          const auto cell = static_cast<Eigen::Index>(lay.cell(i, j, k));
          Idx lo{i, j, k}, hi{i, j, k};
          hi[a] += 1;
          const long flo = lay.face(a, lo), fhi = lay.face(a, hi);
          const double w = (flo >= 0 && fhi >= 0) ? 0.5 : 1.0;
          if (flo >= 0) tc.emplace_back(cell, flo, 0.5), tgc.emplace_back(cell, flo, w);
          if (fhi >= 0) tc.emplace_back(cell, fhi, 0.5), tgc.emplace_back(cell, fhi, w);
        }
    to_centres[a] = assemble(C, N, tc);
    grad_to_centres[a] = assemble(C, N, tgc);
  }
  SpMat stacked = to_centres[0] + to_centres[1] + to_centres[2];  // disjoint column blocks
  from_centres =
      volume.cwiseInverse().asDiagonal() * SpMat(stacked.transpose()) * cell_volume.asDiagonal();
}

Eigen::VectorXd MacOperators::x_average(const Eigen::VectorXd& v) const {
  const int nx = lay.n[0];
  Eigen::VectorXd m(v.size());
  for (int a = 0; a < 3; ++a) {
    const Eigen::Index lines = length(a) / nx;
    Eigen::Map<const Eigen::MatrixXd> c(v.data() + begin(a), nx, lines);
    Eigen::Map<Eigen::MatrixXd>(m.data() + begin(a), nx, lines) =
        c.colwise().mean().replicate(nx, 1);
  }
  return m;
}

}  // namespace bedshear
