#include "bench/dem/TiledBed.hpp"

#include <memory>
#include <numeric>
#include <random>
#include <vector>

#include "bench/dem/BedFromDump.hpp"
#include "dem/DemSimulation.hpp"
#include "grains/Generation.hpp"

namespace bedshear::bench {

namespace {

constexpr double kTile = 0.03, kHeight = 0.05;  // m

Domain tile_domain(int k) {
  Domain d;
  d.lo = {0, 0, 0};
  d.hi = {k * kTile, k * kTile, kHeight};
  d.periodic[0] = d.periodic[1] = true;
  d.periodic[2] = false;
  d.lid = false;
  return d;
}

}  // namespace

System settled_tile(long long steps) {
  Material glass;
  glass.name = "glass";
  System sys = single_material_system(glass, tile_domain(1), 1e-6);
  sys.species = {Species{"large", 0}, Species{"small", 0}};
  const bool periodic[3] = {true, true, false};
  GrainBatch large, small;
  large.species = "large";
  large.count = 150;
  large.diameter_mean = 3e-3;
  small.species = "small";
  small.count = 850;
  small.diameter_mean = 2e-3;
  for (GrainBatch* b : {&large, &small}) {
    b->density = glass.density;
    b->diameter_std = 1e-4;
    b->diameter_cut = 2e-4;
  }
  large.region_lo = {0, 0, 0};
  large.region_hi = {kTile, kTile, 0.012};
  large.seed = 1;
  small.region_lo = {0, 0, 0.012};
  small.region_hi = {kTile, kTile, 0.045};
  small.seed = 2;
  generate_batch(large, 0, sys.domain.lo, sys.domain.hi, periodic, "large", sys.grains);
  generate_batch(small, 1, sys.domain.lo, sys.domain.hi, periodic, "small", sys.grains);
  Simulation sim = peer_simulation(std::move(sys), PeerRun{});
  for (long long s = 0; s < steps; ++s) sim.step(s + 1 == steps);
  return std::move(sim.system());
}

System sheared_tile(const System& tile, long long steps, double z_c) {
  System sys = single_material_system(tile.materials.at(0), tile.domain, tile.clock.dt);
  sys.species = tile.species;
  sys.grains = tile.grains;
  PeerRun run;
  run.shear = true;
  run.z_c = z_c;
  Simulation sim = peer_simulation(std::move(sys), run);
  for (long long s = 0; s < steps; ++s) sim.step(s + 1 == steps);
  return std::move(sim.system());
}

System tiled_bed(const System& tile, int k, std::uint64_t seed) {
  const GrainSet& t = tile.grains;
  const std::size_t n = t.size() * static_cast<std::size_t>(k) * k;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed);
  for (std::size_t i = n - 1; i > 0; --i)  // Fisher-Yates, the same on every library
    std::swap(order[i], order[rng() % (i + 1)]);
  System sys = single_material_system(tile.materials.at(0), tile_domain(k), tile.clock.dt);
  sys.species = tile.species;
  sys.grains.reserve(n);
  for (std::size_t q = 0; q < n; ++q) {
    const std::size_t copy = order[q] / t.size(), i = order[q] % t.size();
    const Vec3 shift{static_cast<double>(copy % k) * kTile, static_cast<double>(copy / k) * kTile,
                     0};
    const double rho = t.mass[i] / t.volume(i);
    sys.grains.add(static_cast<std::int64_t>(q), t.position[i] + shift, 2 * t.radius[i], rho,
                   t.species[i], t.velocity[i], t.omega[i]);
  }
  return sys;
}

}  // namespace bedshear::bench
