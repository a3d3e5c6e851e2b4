// DEM cost per grain-step from 1 000 to 100 000 grains, with the grains in the order they were
// generated in (random places: neighbours anywhere in memory) and kept in spatial order
// (dem/SpatialOrder.hpp), alternating the two at each size in one run. Beds: TiledBed.hpp.
// Prints one line per run (bench/dem/scaling.sh makes the table). The cost is the process's CPU
// time (on a shared machine the wall time also counts the time other processes ran), the wall
// time is printed beside it.
// usage: bench_dem_scaling [GRAIN_STEPS [ROUNDS [k ...]]]
//   GRAIN_STEPS: work per run (default 3e7: 300 steps of 100 000 grains, 200 at least),
//   ROUNDS (default 1), k: tiles per side (default 1 2 4 6 8 10: 1 000 to 100 000 grains)
// env: BEDSHEAR_BENCH_ORDERS = generated | spatial: that order alone (default both)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "bench/dem/BedFromDump.hpp"
#include "bench/dem/TiledBed.hpp"
#include "common/Error.hpp"

namespace {

double work_done(double grains, long long steps) {
  return grains * static_cast<double>(steps);
}

// CPU time of this process, s.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Peak resident memory of this process so far, bytes (Linux), 0 when unknown.
double peak_resident_bytes() {
  std::ifstream in("/proc/self/status");
  for (std::string key; in >> key;) {
    if (key == "VmHWM:") {
      double kb = 0;
      in >> kb;
      return 1024 * kb;
    }
    std::getline(in, key);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bedshear;
  const double work = argc > 1 ? std::atof(argv[1]) : 3e7;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 1;
  std::vector<int> ks;
  for (int a = 3; a < argc; ++a) ks.push_back(std::atoi(argv[a]));
  if (ks.empty()) ks = {1, 2, 4, 6, 8, 10};
  std::vector<bool> orders = {false, true};  // spatial order off, on
  if (const char* o = std::getenv("BEDSHEAR_BENCH_ORDERS")) {
    const std::string only = o;
    if (only != "generated" && only != "spatial") {
      std::fprintf(stderr,
                   "bench_dem_scaling: BEDSHEAR_BENCH_ORDERS is '%s': set it to "
                   "'generated' or 'spatial', or unset it for both\n",
                   o);
      return 2;
    }
    orders = {only == "spatial"};
  }
  try {
    constexpr double z_c = 0.007;  // m: the drag acts on the top layers of the 10 mm bed
    std::map<std::string, System> tiles;
    tiles.emplace("settled", bench::settled_tile(200000));  // 0.2 s: landed and at rest
    // 50 ms of top drag: the top layers move at about U, the list is rebuilt every ~1 000 steps.
    tiles.emplace("sheared", bench::sheared_tile(tiles.at("settled"), 50000, z_c));
    for (const auto& [state, tile] : tiles)
      std::fprintf(stderr, "tile %s: %zu grains, kinetic energy %.3e J\n", state.c_str(),
                   tile.grains.size(), tile.grains.kinetic_energy());
    for (int r = 0; r < rounds; ++r)
      for (int k : ks)
        for (const auto& [state, tile] : tiles)
          for (const bool spatial : orders) {
            bench::PeerRun run;
            run.shear = state == "sheared";
            run.z_c = z_c;
            Simulation sim = bench::peer_simulation(bench::tiled_bed(tile, k, 7), run);
            sim.set_grain_order(spatial);
            sim.set_profiling(true);
            sim.initialise();
            const double n = static_cast<double>(sim.system().grains.size());
            const auto steps = static_cast<long long>(std::max(200.0, work / n));
            const auto t0 = std::chrono::steady_clock::now();
            const double c0 = cpu_seconds();
            for (long long s = 0; s < steps; ++s) sim.step(s + 1 == steps);  // as run() does
            const double cpu = cpu_seconds() - c0;
            const double sec =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            std::map<std::string, double> p;
            for (const auto& e : sim.effects()) e->probe(sim.system(), p);
            std::printf(
                "round %d state %s order %s grains %.0f steps %lld us_per_grain_step %.5f "
                "wall_us_per_grain_step %.5f builds %.0f reorders %lld reorder_share %.4f "
                "contacts_per_grain %.3f peak_resident_MB %.1f\n",
                r, state.c_str(), spatial ? "spatial" : "generated", n, steps,
                1e6 * cpu / (n * static_cast<double>(steps)),
                1e6 * sec / (n * static_cast<double>(steps)), p["contacts/neighbour_builds"],
                sim.reorders(), sim.cost().reorder / sec, p["contacts/count"] / n,
                peak_resident_bytes() / 1e6);
            // Where the time goes, per grain-step (CostProfile, wall time): the integrator only
            // streams through the arrays, the contacts also gather the partners' data.
            const CostProfile& c = sim.cost();
            std::string split =
                "integrator " + std::to_string(1e6 * c.integrator / work_done(n, steps));
            for (const auto& e : c.effects)
              split +=
                  " " + e.effect + " " + std::to_string(1e6 * e.grain_forces / work_done(n, steps));
            std::fprintf(stderr, "split us/grain-step (%s, %s, %.0f grains): %s\n", state.c_str(),
                         spatial ? "spatial" : "generated", n, split.c_str());
            std::fflush(stdout);
          }
  } catch (const Error& e) {
    std::fprintf(stderr, "bench_dem_scaling: %s\n", e.what());
    return 1;
  }
  return 0;
}
