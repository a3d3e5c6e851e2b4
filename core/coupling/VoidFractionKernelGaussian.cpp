#include "coupling/VoidFractionKernelGaussian.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bedshear {

namespace {

// Index of the cell of `faces` holding t (faces[k] <= t < faces[k + 1]), clamped to [0, n - 1]:
// what upper_bound gives, found from the guess of uniform faces and a walk to the right cell
// (none on the uniform x and y faces, a few on graded z faces) instead of a binary search, whose
// branches the processor mispredicts at every grain.
int cell_of(const std::vector<double>& faces, double t) {
  const int n = static_cast<int>(faces.size()) - 1;
  if (std::isnan(t)) return n - 1;  // as upper_bound: no face compares above it
  const double r = (t - faces.front()) / (faces.back() - faces.front()) * n;
  int k = r > 0 ? static_cast<int>(std::min(r, static_cast<double>(n - 1))) : 0;
  while (k > 0 && faces[k] > t) --k;
  while (k < n - 1 && faces[k + 1] <= t) ++k;
  return k;
}

// Adds the integral of the Gaussian centred at xc, cut to [xc - cut, xc + cut] and to the domain,
// over each cell; widens [kmin, kmax] to the cells it touched. `edge`: erf at the cut.
void add_image(const std::vector<double>& faces, double xc, double s, double cut, double edge,
               std::vector<double>& acc, int& kmin, int& kmax) {
  const double lo_cut = xc - cut, hi_cut = xc + cut;
  const double lo = std::max(faces.front(), lo_cut);
  const double hi = std::min(faces.back(), hi_cut);
  if (hi <= lo) return;
  const double q = 1.0 / (std::numbers::sqrt2 * s);
  const int k0 = cell_of(faces, lo), k1 = cell_of(faces, hi);
  kmin = std::min(kmin, k0);
  kmax = std::max(kmax, k1);
  // A cell's lower end is the upper end of the one before (the same argument, so the same bits):
  // one erf per face inside the cut; the cut's own ends take the constant where not clipped
  // (faces[k0] <= lo, so the first lower end is lo).
  double below = lo == lo_cut ? -edge : std::erf((std::max(lo, faces[k0]) - xc) * q);
  for (int k = k0; k <= k1; ++k) {
    const double a = std::max(lo, faces[k]), b = std::min(hi, faces[k + 1]);
    const double above = b == hi && hi == hi_cut ? edge : std::erf((b - xc) * q);
    if (b > a) acc[k] += 0.5 * (above - below);
    below = above;
  }
}

std::vector<double> uniform_faces(double lo, double hi, int n) {
  std::vector<double> f(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) f[k] = lo + (hi - lo) * k / n;
  f[n] = hi;
  return f;
}

}  // namespace

void VoidFractionKernelGaussian::weights_1d(const std::vector<double>& faces, bool periodic,
                                            double x0, double s, double cut,
                                            std::vector<int>& cells, std::vector<double>& w) {
  std::vector<double> acc(faces.size() - 1, 0.0);
  weights_1d(faces, periodic, x0, s, cut, std::erf(cut / (std::numbers::sqrt2 * s)), acc, cells, w);
}

double VoidFractionKernelGaussian::edge_erf(double cutoff) {
  return std::erf(cutoff / std::numbers::sqrt2);
}

// `acc` is zero on entry and on return: only the cells the images touch are summed and reset,
// which adds the same nonzero terms in the same order as a sum over every cell.
void VoidFractionKernelGaussian::weights_1d(const std::vector<double>& faces, bool periodic,
                                            double x0, double s, double cut, double edge,
                                            std::vector<double>& acc, std::vector<int>& cells,
                                            std::vector<double>& w) {
  const int n = static_cast<int>(faces.size()) - 1;
  const double lo = faces.front(), hi = faces.back(), L = hi - lo;
  int kmin = n, kmax = -1;
  if (periodic) {
    const long long m0 = static_cast<long long>(std::floor((lo - x0 - cut) / L));
    const long long m1 = static_cast<long long>(std::ceil((hi - x0 + cut) / L));
    for (long long m = m0; m <= m1; ++m)
      add_image(faces, x0 + static_cast<double>(m) * L, s, cut, edge, acc, kmin, kmax);
  } else {
    add_image(faces, x0, s, cut, edge, acc, kmin, kmax);
    add_image(faces, 2 * lo - x0, s, cut, edge, acc, kmin, kmax);  // mirror in the wall at lo
    add_image(faces, 2 * hi - x0, s, cut, edge, acc, kmin, kmax);  // and at hi
  }
  double total = 0;
  for (int k = kmin; k <= kmax; ++k) total += acc[k];
  cells.clear();
  w.clear();
  if (!(total > 0)) {  // only for a grain far outside the box: keep it in the nearest cell
    for (int k = kmin; k <= kmax; ++k) acc[k] = 0;
    cells.push_back(cell_of(faces, x0));
    w.push_back(1.0);
    return;
  }
  for (int k = kmin; k <= kmax; ++k) {
    if (acc[k] > 0) {
      cells.push_back(k);
      w.push_back(acc[k] / total);
    }
    acc[k] = 0;
  }
}

void VoidFractionKernelGaussian::weights(const Grid& grid, const GrainSet& g,
                                         GrainWeights& out) const {
  const std::vector<double> fx = uniform_faces(grid.lo.x, grid.hi.x, grid.nx);
  const std::vector<double> fy = uniform_faces(grid.lo.y, grid.hi.y, grid.ny);
  out.clear();
  std::vector<int> cx, cy, cz;
  std::vector<double> wx, wy, wz;
  std::vector<double> ax(fx.size() - 1, 0.0), ay(fy.size() - 1, 0.0), az(grid.zf.size() - 1, 0.0);
  const double edge = edge_erf(cutoff_);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double s = width_ * 2 * g.radius[i];
    const double cut = cutoff_ * s;
    const Vec3& p = g.position[i];
    weights_1d(fx, grid.periodic_x, p.x, s, cut, edge, ax, cx, wx);
    weights_1d(fy, grid.periodic_y, p.y, s, cut, edge, ay, cy, wy);
    weights_1d(grid.zf, false, p.z, s, cut, edge, az, cz, wz);
    // Each 1-D list is increasing, so the tensor product lists each cell once in increasing
    // order: appended as GrainWeights::append would, without its copy and check, and written in
    // place (a product that underflows to zero is dropped by not advancing).
    const std::size_t first = out.cell.size();
    const std::size_t most = cx.size() * cy.size() * cz.size();
    out.cell.resize(first + most);
    out.weight.resize(first + most);
    GrainWeights::CellIndex* cell = out.cell.data() + first;
    double* weight = out.weight.data() + first;
    std::size_t n = 0;
    for (std::size_t c = 0; c < cz.size(); ++c)
      for (std::size_t b = 0; b < cy.size(); ++b) {
        const std::size_t row = grid.index(0, cy[b], cz[c]);
        for (std::size_t a = 0; a < cx.size(); ++a) {
          const double wc = wx[a] * wy[b] * wz[c];
          cell[n] = static_cast<GrainWeights::CellIndex>(row + static_cast<std::size_t>(cx[a]));
          weight[n] = wc;
          n += wc != 0.0 ? 1 : 0;
        }
      }
    out.cell.resize(first + n);
    out.weight.resize(first + n);
    out.start.push_back(out.cell.size());
  }
}

}  // namespace bedshear
