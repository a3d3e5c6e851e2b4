// The cost of a picture: a 10 000-grain bed with ~25 000 contacts at 1920 x 1080, per view and
// supersampling factor. The context and shaders are made once (as for movie frames).
#include <benchmark/benchmark.h>

#include "render/Render.hpp"
#include "tests/render/SyntheticBed.hpp"

using namespace bedshear;

namespace {
const Snapshot& bed() {
  static const Snapshot s = render::testing::synthetic_bed({});
  return s;
}

void BM_Render(benchmark::State& state) {
  render::RenderOptions o;
  o.view = static_cast<render::View>(state.range(0));
  o.supersample = static_cast<int>(state.range(1));
  o.highlight = {5000};
  render::Renderer r;
  const Snapshot& s = bed();
  for (auto _ : state) benchmark::DoNotOptimize(r.render(s, o));
  state.counters["grains"] = static_cast<double>(s.grains.id.size());
  state.counters["contacts"] = static_cast<double>(s.contacts.i.size());
  state.SetLabel(render::view_name(o.view) + " 1920x1080 ss" + std::to_string(o.supersample));
}
}  // namespace

BENCHMARK(BM_Render)
    ->ArgsProduct({{0, 1, 2, 3}, {1, 2, 3}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

BENCHMARK_MAIN();
