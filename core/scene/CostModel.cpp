#include "scene/CostModel.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace bedshear {

namespace {
std::size_t fluid_cells(const Scene& scene) {
  for (const auto& e : scene.effects) {
    if (e.name != "fluid") continue;
    double m = 1;
    for (const double n : e.params.real_list("cells")) m *= n;
    return static_cast<std::size_t>(m);
  }
  return 0;
}
}  // namespace

RunSize run_size(const Scene& scene, std::size_t grains, double from_time) {
  const RunConfig& r = scene.run;
  const double fluid_dt = r.dt * r.coupling_interval;
  // The time loop's count: fluid steps while t + dt/2 < end_time.
  double loops = std::max(0.0, std::ceil((r.end_time - from_time - 0.5 * r.dt) / fluid_dt));
  if (r.max_steps > 0) loops = std::min(loops, static_cast<double>(r.max_steps));
  RunSize s;
  s.grains = grains;
  s.cells = fluid_cells(scene);
  s.dem_steps = loops * r.coupling_interval;
  s.fluid_steps = s.cells > 0 ? loops : 0.0;
  return s;
}

CostEstimate estimate_cost(const RunSize& size, const CostConstants& c) {
  const auto n = static_cast<double>(size.grains), m = static_cast<double>(size.cells);
  CostEstimate e;
  e.size = size;
  e.grain_seconds = size.dem_steps * n * c.grain_step;
  e.liquid_seconds = size.fluid_steps * (m * c.cell_step + n * c.coupled_grain_step);
  e.peak_bytes = c.base_bytes + n * c.grain_bytes + m * c.cell_bytes;
  if (size.cells > 0) e.peak_bytes += n * c.coupled_grain_bytes;
  return e;
}

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  // Past a thousand years in days the digits only say that the run will not end.
  constexpr double kYear = 365.25 * 86400;
  if (s >= 1000 * kYear) return fmt::format("{:.3g} years", s / kYear);
  if (s >= 4 * 86400.0) return fmt::format("{:.1f} days", s / 86400);
  const auto t = static_cast<long long>(s + 0.5);
  if (t >= 3600) return fmt::format("{}h{:02d}m", t / 3600, (t / 60) % 60);
  if (t >= 60) return fmt::format("{}m{:02d}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

}  // namespace bedshear
