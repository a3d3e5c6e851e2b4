// Grain generation as the paper does it: Gaussian diameters truncated at mean +- cut (GSL's
// Mersenne twister, seeded by the batch), counts from a solid volume, random sequential placement
// without overlap. Overlap tests use a cell grid of one maximum diameter, so placing N grains
// costs O(N) tests on average.
#include "grains/Generation.hpp"

#include <fmt/format.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "common/CellIndex.hpp"
#include "common/Error.hpp"
#include "common/MemoryBudget.hpp"

namespace bedshear {

namespace {

// Smallest share of the Gaussian the window mean +- cut may keep (cut >= 0.0125 sd): at most
// 100 draws per accepted diameter on average.
constexpr double kMinAccepted = 0.01;
constexpr double kMinCutOverStd = 0.0125331;  // erf(x / sqrt 2) = 0.01
constexpr double kMaxPacking = 0.64;          // random close packing of spheres
// Bytes of GrainSet's arrays per grain (id, seven Vec3, four doubles, species, fixed) plus the
// drawn diameter: a lower bound of a run's memory per grain.
constexpr double kBytesPerGrain = 8 + 7 * 24 + 4 * 8 + 4 + 1 + 8;

struct RngDeleter {
  void operator()(gsl_rng* r) const { gsl_rng_free(r); }
};

// Mean of d^3 for the truncated Gaussian (composite Simpson on [mean - cut, mean + cut]).
double mean_cube(double mean, double sd, double cut) {
  if (sd <= 0 || cut <= 0) return mean * mean * mean;
  const int n = 2000;
  const double h = 2 * cut / n;
  double num = 0, den = 0;
  for (int k = 0; k <= n; ++k) {
    const double x = -cut + k * h;
    const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    const double p = std::exp(-0.5 * x * x / (sd * sd));
    const double d = mean + x;
    num += w * p * d * d * d;
    den += w * p;
  }
  return num / den;
}

// Cells of one maximum diameter covering the region (plus a margin), holding grain indices.
class PlacementGrid {
  static constexpr int kMostCells = 1 << 24;  // per side

 public:
  // `most`: the most cells in all (a few per grain suffice).
  PlacementGrid(const Vec3& lo, const Vec3& hi, double cell, const bool wrap[3], const Vec3& box,
                double most)
      : lo_(lo), box_(box) {
    for (int a = 0; a < 3; ++a) {
      wrap_[a] = wrap[a];
      n_[a] = clamped_count(std::ceil((hi[a] - lo[a]) / cell), kMostCells);
      if (wrap_[a]) {  // the full periodic length: cells must tile it exactly
        n_[a] = clamped_count(std::floor((hi[a] - lo[a]) / cell), kMostCells);
        cell_a_[a] = (hi[a] - lo[a]) / n_[a];
      } else {
        cell_a_[a] = cell;
      }
    }
    // A region far larger than its grains (kilometres long) would need more cells than memory:
    // coarser cells (never narrower than `cell`) find the same overlaps.
    while (static_cast<double>(n_[0]) * n_[1] * n_[2] > most) {
      const int a = static_cast<int>(std::max_element(n_, n_ + 3) - n_);
      n_[a] = std::max(1, n_[a] / 2);
      cell_a_[a] = std::max(cell, (hi[a] - lo[a]) / n_[a]);
    }
    start_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], -1);
  }
  int coord(double x, int a) const {
    if (!wrap_[a]) return clamped_cell((x - lo_[a]) / cell_a_[a], n_[a]);
    // Wrapped: a coordinate a period outside lands in the cell it is an image of.
    const double f = std::floor((x - lo_[a]) / cell_a_[a]);
    const double w = f - n_[a] * std::floor(f / n_[a]);
    return w >= 0 && w < n_[a] ? static_cast<int>(w) : 0;  // NaN or inf: any cell
  }
  void insert(std::size_t i, const Vec3& x) {
    const std::size_t c = index(coord(x.x, 0), coord(x.y, 1), coord(x.z, 2));
    if (next_.size() <= i) next_.resize(i + 1, -1);
    next_[i] = start_[c];
    start_[c] = static_cast<long long>(i);
  }
  // True when a sphere (x, r) overlaps any inserted grain of `g`.
  bool overlaps(const Vec3& x, double r, const GrainSet& g) const {
    const int c[3] = {coord(x.x, 0), coord(x.y, 1), coord(x.z, 2)};
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int q[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
          bool ok = true;
          for (int a = 0; a < 3; ++a) {
            if (q[a] >= 0 && q[a] < n_[a]) continue;
            if (wrap_[a])
              q[a] = (q[a] + n_[a]) % n_[a];
            else
              ok = false;
          }
          if (!ok) continue;
          // With fewer than three cells along a wrapped axis the same cell comes up twice:
          // harmless, the test is repeated.
          for (long long k = start_[index(q[0], q[1], q[2])]; k >= 0; k = next_[k]) {
            Vec3 d = x - g.position[k];
            for (int a = 0; a < 3; ++a)
              if (wrap_[a]) d[a] -= box_[a] * std::nearbyint(d[a] / box_[a]);
            const double rr = r + g.radius[k];
            if (norm2(d) < rr * rr) return true;
          }
        }
    return false;
  }

 private:
  std::size_t index(int x, int y, int z) const {
    return static_cast<std::size_t>(x) + n_[0] * (static_cast<std::size_t>(y) + n_[1] * z);
  }
  Vec3 lo_;
  Vec3 box_;
  bool wrap_[3];
  int n_[3];
  double cell_a_[3];
  std::vector<long long> start_, next_;
};

}  // namespace

void generate_batch(const GrainBatch& b, int species_index, const Vec3& box_lo, const Vec3& box_hi,
                    const bool periodic[3], const std::string& where, GrainSet& grains) {
  std::int64_t next_id = 0;
  for (std::int64_t id : grains.id) next_id = std::max(next_id, id + 1);

  if (!b.positions.empty()) {
    if (b.diameters.size() != b.positions.size() && b.diameters.size() != 1)
      throw InputError(where + ".diameters", "needs one diameter per position (or a single one)",
                       "give as many diameters as positions");
    if (!b.velocities.empty() && b.velocities.size() != b.positions.size())
      throw InputError(where + ".velocities", "needs one velocity per position",
                       "give as many velocities as positions, or none");
    for (std::size_t k = 0; k < b.positions.size(); ++k) {
      const double d = b.diameters.size() == 1 ? b.diameters[0] : b.diameters[k];
      if (!(d > 0))
        throw InputError(where + ".diameters", "diameters must be positive", "fix the value");
      grains.add(next_id++, b.positions[k], d, b.density, species_index,
                 b.velocities.empty() ? Vec3{} : b.velocities[k]);
    }
    return;
  }

  if (!(b.diameter_mean > 0))
    throw InputError(where + " key 'diameter'", "must be positive", "give the mean diameter in m");
  if (b.diameter_std < 0 || b.diameter_cut < 0 || b.diameter_cut >= b.diameter_mean)
    throw InputError(where + " key 'diameter_cut'", "needs 0 <= std and 0 <= cut < mean",
                     "give the standard deviation and truncation half-width in m");
  const double sd = b.diameter_std, cut = b.diameter_std > 0 ? b.diameter_cut : 0.0;
  // Diameters are drawn by rejection: a window holding a tiny share of the Gaussian would
  // reject (practically) forever, so it is refused.
  const double accepted = sd > 0 ? std::erf(cut / (sd * std::numbers::sqrt2)) : 1.0;
  if (!(accepted >= kMinAccepted))
    throw InputError(where + " key 'diameter_cut'",
                     fmt::format("diameter_cut = {:g} m keeps {:.2g} % of the Gaussian of "
                                 "diameter_std = {:g} m: the diameters cannot be drawn",
                                 b.diameter_cut, 100 * accepted, sd),
                     fmt::format("set diameter_cut >= {:.3g} m (typically 2 to 3 diameter_std), "
                                 "or diameter_std = 0 for one diameter",
                                 1.001 * kMinCutOverStd * sd));
  // The count in double first: solid_volume = 1e300 must not overflow an integer.
  const double mean_volume = std::numbers::pi / 6 * mean_cube(b.diameter_mean, sd, cut);
  const double wanted = b.count > 0 ? static_cast<double>(b.count) : b.solid_volume / mean_volume;
  check_memory(wanted * kBytesPerGrain,
               where + (b.count > 0 ? " key 'count'" : " key 'solid_volume'"),
               std::isfinite(wanted) ? fmt::format("{:.4g} grains", wanted)
                                     : std::string("more than 1e308 grains"),
               "lower count or solid_volume");
  double region_volume = 1;
  for (int a = 0; a < 3; ++a) region_volume *= b.region_hi[a] - b.region_lo[a];
  if (wanted * mean_volume > kMaxPacking * region_volume)
    throw InputError(where + (b.count > 0 ? " key 'count'" : " key 'solid_volume'"),
                     fmt::format("{:.4g} grains of {:g} m^3 on average fill {:.3g} of the region's "
                                 "{:g} m^3, above the densest random packing {:g}",
                                 wanted, mean_volume, wanted * mean_volume / region_volume,
                                 region_volume, kMaxPacking),
                     "enlarge region_lo/region_hi or lower the count");
  const long long count = std::llround(wanted);
  if (count <= 0)
    throw InputError(where, "neither a positive count nor a solid volume",
                     "set `count` or `solid_volume`");

  std::unique_ptr<gsl_rng, RngDeleter> rng(gsl_rng_alloc(gsl_rng_mt19937));
  gsl_rng_set(rng.get(), b.seed);

  // Diameters first (a fixed stream per seed), placed largest first: the big ones find room.
  std::vector<double> diam(static_cast<std::size_t>(count));
  for (double& d : diam) {
    double x = 0;
    // With >= 1 % accepted, 10^5 rejections in a row has probability 1e-436: the bound only
    // makes the loop finite by construction.
    for (int t = 0; sd > 0; ++t) {
      x = gsl_ran_gaussian(rng.get(), sd);
      if (std::fabs(x) <= cut) break;
      if (t == 100000) throw NumericalError(where + ": no diameter drawn in 10^5 tries");
    }
    d = b.diameter_mean + x;
  }
  std::sort(diam.begin(), diam.end(), std::greater<>());

  // Along an axis where the region spans the whole periodic box, positions wrap; elsewhere the
  // sphere stays inside the region.
  bool wrap[3];
  const Vec3 box = box_hi - box_lo;
  for (int a = 0; a < 3; ++a)
    wrap[a] = periodic[a] && b.region_lo[a] <= box_lo[a] && b.region_hi[a] >= box_hi[a];
  Vec3 glo = b.region_lo, ghi = b.region_hi;
  for (int a = 0; a < 3; ++a)
    if (wrap[a]) {
      glo[a] = box_lo[a];
      ghi[a] = box_hi[a];
    }
  double dmax = diam.front();
  for (double r : grains.radius) dmax = std::max(dmax, 2 * r);
  for (int a = 0; a < 3; ++a)
    if (!wrap[a]) {
      glo[a] -= dmax;
      ghi[a] += dmax;
    }
  // As the neighbour list: about 8 cells a grain, never fewer than 2^16 (small regions keep their
  // cells of one diameter).
  const double grains_placed = static_cast<double>(grains.size() + diam.size());
  PlacementGrid grid(glo, ghi, dmax, wrap, box, std::max(65536.0, 8 * grains_placed));
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const Vec3& x = grains.position[i];
    bool near = true;
    for (int a = 0; a < 3; ++a)
      if (!wrap[a] && (x[a] < glo[a] || x[a] > ghi[a])) near = false;
    if (near) grid.insert(i, x);
  }

  const int max_tries = 2000;
  grains.reserve(grains.size() + diam.size());
  for (std::size_t k = 0; k < diam.size(); ++k) {
    const double r = 0.5 * diam[k];
    Vec3 lo = b.region_lo, hi = b.region_hi;
    for (int a = 0; a < 3; ++a) {
      if (wrap[a]) {
        lo[a] = box_lo[a];
        hi[a] = box_hi[a];
      } else {
        lo[a] += r;
        hi[a] -= r;
      }
    }
    if (!(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z))
      throw InputError(where + ".region", "the region is narrower than a grain",
                       "enlarge region_lo/region_hi");
    bool placed = false;
    for (int t = 0; t < max_tries && !placed; ++t) {
      Vec3 x;
      for (int a = 0; a < 3; ++a) x[a] = lo[a] + gsl_rng_uniform(rng.get()) * (hi[a] - lo[a]);
      if (grid.overlaps(x, r, grains)) continue;
      grid.insert(grains.size(), x);
      grains.add(next_id++, x, diam[k], b.density, species_index);
      placed = true;
    }
    if (!placed)
      throw InputError(where + ".region",
                       "no room for grain " + std::to_string(k + 1) + " of " +
                           std::to_string(diam.size()) + " after " + std::to_string(max_tries) +
                           " random tries (random placement jams near a solid fraction of 0.3)",
                       "enlarge the region (grains settle later) or lower the count");
  }
}

}  // namespace bedshear
