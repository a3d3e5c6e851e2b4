#pragma once
// Grain sets for the coupling tests.
#include <random>
#include <vector>

#include "grains/GrainSet.hpp"
#include "mesh/Grid.hpp"

namespace bedshear::test {

// n grains of diameter d at random places anywhere in the grid's box (so some straddle the
// periodic sides and some stick through walls), deterministic for a given seed.
inline GrainSet random_grains(const Grid& grid, int n, double d, unsigned seed = 7,
                              double density = 2500) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  GrainSet g;
  for (int i = 0; i < n; ++i) {
    const Vec3 x{grid.lo.x + u(rng) * (grid.hi.x - grid.lo.x),
                 grid.lo.y + u(rng) * (grid.hi.y - grid.lo.y),
                 grid.lo.z + u(rng) * (grid.hi.z - grid.lo.z)};
    g.add(i, x, d * (0.8 + 0.4 * u(rng)), density, 0);
  }
  return g;
}

// Fills `v` with vectors of components uniform in [-scale, scale] (each axis its own scale),
// deterministic for a given seed: the grains' velocities or the liquid's of a test.
inline void random_vectors(std::vector<Vec3>& v, const Vec3& scale, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (auto& x : v) x = {scale.x * u(rng), scale.y * u(rng), scale.z * u(rng)};
}

// A simple-cubic lattice of grains of diameter d at solid fraction phi filling z in [z0, z1]
// (rows offset so the lattice is not aligned with the cells).
inline GrainSet lattice_grains(const Grid& grid, double d, double phi, double z0, double z1,
                               double density = 2500) {
  const double vp = 3.14159265358979323846 / 6 * d * d * d;
  const double s = std::cbrt(vp / phi);
  GrainSet g;
  std::int64_t id = 0;
  for (double z = z0 + 0.5 * s; z < z1; z += s)
    for (double y = grid.lo.y + 0.5 * s; y < grid.hi.y; y += s)
      for (double x = grid.lo.x + 0.5 * s; x < grid.hi.x; x += s)
        g.add(id++, {x, y, z}, d, density, 0);
  return g;
}

inline double total_volume(const GrainSet& g) {
  double v = 0;
  for (std::size_t i = 0; i < g.size(); ++i) v += g.volume(i);
  return v;
}

}  // namespace bedshear::test
