// DEM cost per grain-step from 1 000 to 100 000 grains, in three arrangements of the same grains,
// alternating at each size in one run (beds: TiledBed.hpp):
//   generated: one bed, grains in the order they were generated in (random places: neighbours
//              anywhere in memory);
//   spatial:   one bed kept in spatial order (dem/SpatialOrder.hpp), as runs are;
//   separate:  the k x k tiles as k^2 separate simulations of 1 000 grains, stepped in turn: no
//              pair joins two tiles and each step of a tile runs in cache, but between two steps
//              of one tile the others' data have evicted it. What a step costs when each grain's
//              state comes from memory once a step and nothing else is far: the floor of any
//              order, and of a step tiled over blocks of grains.
// Prints one line per run (bench/dem/scaling.sh makes the table), then the memory bandwidth of a
// stream over arrays larger than any cache, measured in the same process. The cost is
// the process's CPU time (on a shared machine the wall time also counts the time other processes
// ran), the wall time is printed beside it.
// usage: bench_dem_scaling [GRAIN_STEPS [ROUNDS [k ...]]]
//   GRAIN_STEPS: work per run (default 3e7: 300 steps of 100 000 grains, 200 at least),
//   ROUNDS (default 1), k: tiles per side (default 1 2 4 6 8 10: 1 000 to 100 000 grains)
// env: BEDSHEAR_BENCH_ORDERS = generated | spatial | separate: that arrangement alone (default all)
//      BEDSHEAR_BENCH_VISIT_STEPS = s: each separate tile takes s steps in turn (default 1)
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

// Restarts the peak above at the memory resident now (Linux 4.0 and later: "5" to clear_refs), so
// that each run's peak is its own, not that of the largest run before it. False when refused.
bool reset_peak_resident() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

// Memory bandwidth, GB/s: the best of a few passes of c = a + s b over three arrays of `bytes`
// in all (each byte read or written once, counted once).
double stream_bandwidth(double bytes) {
  const auto n = static_cast<std::size_t>(bytes / 24);
  std::vector<double> a(n, 1.0), b(n, 2.0), c(n, 0.0);
  double best = 0;
  for (int pass = 0; pass < 5; ++pass) {
    const auto t0 = std::chrono::steady_clock::now();
    const double scale = 1.0 + 1e-3 * pass;
    for (std::size_t i = 0; i < n; ++i) c[i] = a[i] + scale * b[i];
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    a[pass % n] = c[(7 * pass) % n];  // each pass reads what the last one wrote
    best = std::max(best, 24.0 * static_cast<double>(n) / sec / 1e9);
  }
  return best;
}

enum class Arrangement { generated, spatial, separate };

const char* name(Arrangement a) {
  switch (a) {
    case Arrangement::generated:
      return "generated";
    case Arrangement::spatial:
      return "spatial";
    case Arrangement::separate:
      return "separate";
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bedshear;
  const double work = argc > 1 ? std::atof(argv[1]) : 3e7;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 1;
  std::vector<int> ks;
  for (int a = 3; a < argc; ++a) ks.push_back(std::atoi(argv[a]));
  if (ks.empty()) ks = {1, 2, 4, 6, 8, 10};
  std::vector<Arrangement> arrangements = {Arrangement::generated, Arrangement::spatial,
                                           Arrangement::separate};
  if (const char* o = std::getenv("BEDSHEAR_BENCH_ORDERS")) {
    const std::string only = o;
    const auto it = std::find_if(arrangements.begin(), arrangements.end(),
                                 [&](Arrangement a) { return only == name(a); });
    if (it == arrangements.end()) {
      std::fprintf(stderr,
                   "bench_dem_scaling: BEDSHEAR_BENCH_ORDERS is '%s': set it to "
                   "'generated', 'spatial' or 'separate', or unset it for all three\n",
                   o);
      return 2;
    }
    arrangements = {*it};
  }
  // The separate tiles can also take several steps each in turn: what a step reusing its
  // grains' state while in cache over several steps would cost (the other arrangements always
  // take one).
  long long visit_steps = 1;
  if (const char* v = std::getenv("BEDSHEAR_BENCH_VISIT_STEPS")) {
    visit_steps = std::atoll(v);
    if (visit_steps < 1) {
      std::fprintf(stderr,
                   "bench_dem_scaling: BEDSHEAR_BENCH_VISIT_STEPS is '%s': set it to a whole "
                   "number of steps, 1 or more, or unset it for 1\n",
                   v);
      return 2;
    }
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
          for (const Arrangement arrangement : arrangements) {
            // The beds of the run before are freed: what stays resident is the allocator's.
            const bool peak_own = reset_peak_resident();
            bench::PeerRun run;
            run.shear = state == "sheared";
            run.z_c = z_c;
            std::vector<Simulation> sims;
            if (arrangement == Arrangement::separate)
              for (int c = 0; c < k * k; ++c)
                sims.push_back(bench::peer_simulation(bench::tiled_bed(tile, 1, 7 + c), run));
            else
              sims.push_back(bench::peer_simulation(bench::tiled_bed(tile, k, 7), run));
            double n = 0;
            for (Simulation& sim : sims) {
              sim.set_grain_order(arrangement != Arrangement::generated);
              sim.set_profiling(true);
              sim.initialise();
              n += static_cast<double>(sim.system().grains.size());
            }
            const auto steps = static_cast<long long>(std::max(200.0, work / n));
            const long long visit = arrangement == Arrangement::separate ? visit_steps : 1;
            const auto t0 = std::chrono::steady_clock::now();
            const double c0 = cpu_seconds();
            // Each simulation takes `visit` steps in turn (1 but with BEDSHEAR_BENCH_VISIT_STEPS).
            for (long long s = 0; s < steps; s += visit)
              for (Simulation& sim : sims)
                for (long long v = s; v < std::min(steps, s + visit); ++v)
                  sim.step(v + 1 == steps);  // as run() does
            const double cpu = cpu_seconds() - c0;
            const double sec =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            std::map<std::string, double> p;
            double builds = 0, contacts = 0, reorder = 0;
            long long reorders = 0;
            for (const Simulation& sim : sims) {
              p.clear();
              for (const auto& e : sim.effects()) e->probe(sim.system(), p);
              builds = std::max(builds, p["contacts/neighbour_builds"]);
              contacts += p["contacts/count"];
              reorders = std::max(reorders, sim.reorders());
              reorder += sim.cost().reorder;
            }
            std::printf(
                "round %d state %s order %s grains %.0f steps %lld visit_steps %lld "
                "us_per_grain_step %.5f "
                "wall_us_per_grain_step %.5f builds %.0f reorders %lld reorder_share %.4f "
                "contacts_per_grain %.3f peak_resident_MB %.1f peak_of %s\n",
                r, state.c_str(), name(arrangement), n, steps, visit,
                1e6 * cpu / work_done(n, steps), 1e6 * sec / work_done(n, steps), builds, reorders,
                reorder / sec, contacts / n, peak_resident_bytes() / 1e6,
                peak_own ? "run" : "process");
            // Where the time goes, per grain-step (CostProfile, wall time): the integrator only
            // streams through the arrays, the contacts also gather the partners' data.
            CostProfile c = sims.front().cost();
            for (std::size_t q = 1; q < sims.size(); ++q) {
              c.integrator += sims[q].cost().integrator;
              for (std::size_t e = 0; e < c.effects.size(); ++e)
                c.effects[e].grain_forces += sims[q].cost().effects[e].grain_forces;
            }
            std::string split =
                "integrator " + std::to_string(1e6 * c.integrator / work_done(n, steps));
            for (const auto& e : c.effects)
              split +=
                  " " + e.effect + " " + std::to_string(1e6 * e.grain_forces / work_done(n, steps));
            std::fprintf(stderr, "split us/grain-step (%s, %s, %.0f grains): %s\n", state.c_str(),
                         name(arrangement), n, split.c_str());
            std::fflush(stdout);
          }
    // Last, after the beds are freed: 200 MB, twice the peak memory of the 100 000-grain bed,
    // beyond any cache.
    std::printf("stream_GB_per_s %.2f\n", stream_bandwidth(2e8));
  } catch (const Error& e) {
    std::fprintf(stderr, "bench_dem_scaling: %s\n", e.what());
    return 1;
  }
  return 0;
}
