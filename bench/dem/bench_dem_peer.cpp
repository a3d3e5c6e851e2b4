// Times bedshear's DEM step on a LIGGGHTS bed (see BedFromDump.hpp), in the form run_peer.sh
// collects: loop time, microseconds per grain per step, neighbour builds, contacts.
// usage: bench_dem_peer DUMP Lx Ly STEPS SHEAR(0|1) [z_c] [skin]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "bench/dem/BedFromDump.hpp"
#include "common/Error.hpp"

int main(int argc, char** argv) {
  using namespace bedshear;
  if (argc < 6) {
    std::fprintf(stderr, "usage: %s DUMP Lx Ly STEPS SHEAR(0|1) [z_c] [skin]\n", argv[0]);
    return 2;
  }
  try {
    const double Lx = std::atof(argv[2]), Ly = std::atof(argv[3]);
    const long long steps = std::atoll(argv[4]);
    bench::PeerRun run;
    run.shear = std::atoi(argv[5]) != 0;
    if (argc > 6) run.z_c = std::atof(argv[6]);
    if (argc > 7) run.skin = std::atof(argv[7]);
    Simulation sim = bench::peer_simulation(bench::bed_from_dump(argv[1], Lx, Ly, 1e-6), run);
    sim.initialise();
    const auto t0 = std::chrono::steady_clock::now();
    for (long long k = 0; k < steps; ++k) sim.step(k + 1 == steps);  // as run() does
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::map<std::string, double> p;
    for (const auto& e : sim.effects()) e->probe(sim.system(), p);
    const double n = static_cast<double>(sim.system().grains.size());
    std::printf(
        "grains %.0f steps %lld loop_seconds %.4f us_per_grain_step %.5f builds %.0f "
        "contacts %.0f wall_contacts %.0f kinetic_energy %.6e\n",
        n, steps, s, 1e6 * s / (n * static_cast<double>(steps)), p["contacts/neighbour_builds"],
        p["contacts/count"], p["walls/count"], sim.system().grains.kinetic_energy());
  } catch (const Error& e) {
    std::fprintf(stderr, "bench_dem_peer: %s\n", e.what());
    return 1;
  }
  return 0;
}
