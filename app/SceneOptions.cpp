#include "app/SceneOptions.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/Error.hpp"

namespace bedshear::app {

void apply_end_time(Scene& scene, const std::optional<double>& end_time) {
  if (!end_time) return;
  const double t = *end_time;
  if (!std::isfinite(t) || !(t > 0))
    throw InputError("--end-time", fmt::format("{:g} is not a finite time > 0", t),
                     "give the simulated end time in s, e.g. --end-time 0.5");
  scene.run.end_time = t;
}

}  // namespace bedshear::app
