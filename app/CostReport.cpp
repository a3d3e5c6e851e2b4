#include "app/CostReport.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include "app/JsonText.hpp"
#include "common/MemoryBudget.hpp"

namespace bedshear::app {

std::string cost_summary(const CostEstimate& e) {
  return fmt::format(
      "wall time ~ {} (grains {}, liquid and coupling {}), peak memory ~ {}; {} grains, {} cells, "
      "{:.4g} DEM steps, {:.4g} fluid steps",
      format_duration(e.wall_seconds()), format_duration(e.grain_seconds),
      format_duration(e.liquid_seconds), format_bytes(e.peak_bytes), e.size.grains, e.size.cells,
      e.size.dem_steps, e.size.fluid_steps);
}

std::string cost_json(const std::string& scene, const CostEstimate& e) {
  return fmt::format(
      "{{\"scene\": \"{}\", \"grains\": {}, \"cells\": {}, \"dem_steps\": {:.17g}, "
      "\"fluid_steps\": {:.17g}, \"grain_seconds\": {:.6g}, \"liquid_seconds\": {:.6g}, "
      "\"wall_seconds\": {:.6g}, \"peak_memory_bytes\": {:.6g}}}",
      json_escaped(scene), e.size.grains, e.size.cells, e.size.dem_steps, e.size.fluid_steps,
      e.grain_seconds, e.liquid_seconds, e.wall_seconds(), e.peak_bytes);
}

double peak_resident_bytes() {
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) != 0) return 0;
  return 1024.0 * static_cast<double>(u.ru_maxrss);  // Linux: kilobytes
}

}  // namespace bedshear::app
