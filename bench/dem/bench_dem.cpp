// Google Benchmark of bedshear's DEM step (contacts, walls, gravity; optional top drag) on a
// LIGGGHTS bed given by BEDSHEAR_BENCH_DUMP (with BEDSHEAR_BENCH_LX, _LY; see run_peer.sh for
// how the dumps are made). Reports items (grain-steps) per second.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "bench/dem/BedFromDump.hpp"

namespace {

void BM_DemStep(benchmark::State& state) {
  using namespace bedshear;
  const char* dump = std::getenv("BEDSHEAR_BENCH_DUMP");
  if (!dump) {
    state.SkipWithError("set BEDSHEAR_BENCH_DUMP (and BEDSHEAR_BENCH_LX, BEDSHEAR_BENCH_LY)");
    return;
  }
  const char* lx = std::getenv("BEDSHEAR_BENCH_LX");
  const char* ly = std::getenv("BEDSHEAR_BENCH_LY");
  bench::PeerRun run;
  run.shear = state.range(0) != 0;
  Simulation sim = bench::peer_simulation(
      bench::bed_from_dump(dump, lx ? std::atof(lx) : 0.03, ly ? std::atof(ly) : 0.015, 1e-6), run);
  sim.initialise();
  for (auto _ : state) sim.step(false);  // a step whose state no snapshot reads, as most of a run
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(sim.system().grains.size()));
}
BENCHMARK(BM_DemStep)->Arg(0)->Arg(1)->ArgName("shear")->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
