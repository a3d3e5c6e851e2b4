#include "analysis/AnalysisOptions.hpp"

#include <fmt/format.h>

#include <cmath>
#include <utility>

#include "common/Error.hpp"

namespace bedshear::analysis {

namespace {

void positive(double v, const char* key, const char* example) {
  if (!std::isfinite(v) || !(v > 0))
    throw InputError(fmt::format("--{}", key), fmt::format("{:g} is not a finite number > 0", v),
                     fmt::format("give e.g. --{} {}", key, example));
}

// Lengths in d whose ratio to the bin width counts bins (ints): bounded so that no count
// overflows, far beyond what a profile needs.
void in_d(double v, double lo, double hi, const char* key, const char* example) {
  positive(v, key, example);
  if (v < lo || v > hi)
    throw InputError(fmt::format("--{}", key),
                     fmt::format("{:g} d is outside [{:g}, {:g}] d", v, lo, hi),
                     fmt::format("give e.g. --{} {}", key, example));
}

void at_most(int v, int most, const char* key, const char* why) {
  if (v > most)
    throw InputError(fmt::format("--{}", key), fmt::format("{} is above {} ({})", v, most, why),
                     fmt::format("give --{} {} or fewer", key, most));
}

void at_least(int v, int least, const char* key) {
  if (v < least)
    throw InputError(fmt::format("--{}", key), fmt::format("{} is below {}", v, least),
                     fmt::format("give --{} {} or more", key, least));
}

}  // namespace

void validate(const AnalysisOptions& o) {
  for (const auto& [t, key] : {std::pair{o.from, "from"}, std::pair{o.to, "to"}})
    if (std::isnan(t))
      throw InputError(fmt::format("--{}", key), "nan is not a time",
                       fmt::format("give --{} in s, e.g. --{} 0.5", key, key));
  if (!(o.from <= o.to))
    throw InputError("--from/--to", fmt::format("the window [{:g}, {:g}] s is empty", o.from, o.to),
                     "give --from below --to (times in s)");
  in_d(o.bin_width, 1e-3, 1e3, "bin-width", "0.25 (in mean diameters d)");
  if (!std::isfinite(o.contact_ratio) || o.contact_ratio < 0)
    throw InputError("--contact-ratio",
                     fmt::format("{:g} is not a finite number >= 0", o.contact_ratio),
                     "give V_s/(A_cont d), 0.1 after Houssais et al.");
  in_d(o.saturation_window, 1e-3, 1e4, "saturation-window", "1 (in d)");
  positive(o.surface_band, "surface-band", "1 (in d)");
  positive(o.force_threshold, "force-threshold", "0.2");
  if (!std::isfinite(o.creep_from) || o.creep_from < 0)
    throw InputError("--creep-from", fmt::format("{:g} is not a finite number >= 0", o.creep_from),
                     "give the height above the floor in d, e.g. 1");
  if (!(o.tail > 0 && o.tail <= 1))
    throw InputError("--tail", fmt::format("{:g} is not in (0, 1]", o.tail),
                     "give the last fraction of the window, e.g. 0.1667");
  positive(o.theta_critical, "theta-critical", "0.1");
  at_least(o.kink_points, 2, "kink-points");
  at_least(o.blocks, 2, "blocks");
  at_least(o.min_blocks, 2, "min-blocks");
  at_least(o.tracked, 0, "tracked");
  at_least(o.angle_bins, 4, "angle-bins");
  at_most(o.angle_bins, 3600, "angle-bins", "bins of 0.1 deg");
}

}  // namespace bedshear::analysis
