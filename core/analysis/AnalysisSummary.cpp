// summary.md of `bedshear analyze`: what a reader checks first, with the method of every error.
#include <fmt/format.h>

#include <cmath>

#include "analysis/AnalysisOutput.hpp"

namespace bedshear::analysis {

namespace {

std::string number(double v) {
  return std::isfinite(v) ? fmt::format("{:.4g}", v) : "–";
}

}  // namespace

std::string summary_markdown(const BedAnalysis& a, const AnalysisOptions& o,
                             const std::string& run) {
  const BedConstants& c = a.constants;
  std::string md = fmt::format("# Bed analysis of `{}`\n\n", run);
  md += fmt::format(
      "{} snapshots from t = {} s to {} s; z bins of {} d = {} mm; d = {} mm "
      "(solid-volume-weighted mean diameter); rho_p = {} kg/m³, rho_f = {} kg/m³, eta = {} Pa s, "
      "g = {} m/s², H = {} mm.\n\n",
      a.times.size(), number(a.times.front()), number(a.times.back()), number(o.bin_width),
      number(o.bin_width * c.diameter * 1e3), number(c.diameter * 1e3), number(c.grain_density),
      number(c.fluid_density), number(c.viscosity), number(c.gravity), number(c.lid_height * 1e3));
  md += "| quantity | value | error | unit | |\n|---|---|---|---|---|\n";
  for (const Scalar& s : a.scalars)
    md += fmt::format("| `{}` | {} | {} | {} | {} |\n", s.name, number(s.value), number(s.error),
                      s.unit, s.doc);
  md += fmt::format(
      "\nError bars. Time averages of profiles (phi, V_x, Z, forces, C_l, tau): blocking "
      "(Flyvbjerg & Petersen 1989), the largest standard error over the levels with at least {} "
      "blocks, so that correlation between snapshots is accounted for. Quantities derived from "
      "the mean profiles (the table above, the rheology profiles): the standard error of their "
      "values over {} contiguous blocks of the window.\n",
      o.min_blocks, std::min<std::size_t>(static_cast<std::size_t>(o.blocks), a.times.size()));
  if (a.large >= 0) {
    const ExponentialFit& f = a.alpha_fit;
    md += fmt::format("\n## Segregation\n\nLarge species `{}`, small `{}`. alpha(t_end) = {}. ",
                      a.species[static_cast<std::size_t>(a.large)],
                      a.species[static_cast<std::size_t>(a.small)], number(a.alpha.back()));
    md += f.ok ? fmt::format(
                     "Fit alpha = A (1 - exp(-(t - t0)/tau)): A = {} ± {}, tau = {} ± {} s "
                     "(rms residual {}){}.\n",
                     number(f.amplitude), number(f.amplitude_error), number(f.time_constant),
                     number(f.time_constant_error), number(f.rms),
                     f.time_constant_error > f.time_constant
                         ? "; tau is not constrained by these data (its error exceeds it)"
                         : "")
               : "No exponential fit: " + f.message + ".\n";
    if (f.ok)
      md += fmt::format("Initial slope of alpha(t), least squares through alpha(t0) = 0: {} 1/s.\n",
                        number(f.initial_slope));
    md += fmt::format("Final <C_l>(z) over t >= {} s.\n", number(a.tail_from));
    if (!a.layers.empty()) {
      md +=
          "\n## Layers\n\n| layer | from z/d | to z/d | tracked grains | contacts counted |\n"
          "|---|---|---|---|---|\n";
      for (const Layer& l : a.layers) {
        double n = 0;
        for (double v : l.angle_counts) n += v;
        std::string ids;
        for (std::size_t col : l.tracked)
          ids += (ids.empty() ? "" : ", ") + std::to_string(a.track_ids[col]);
        md += fmt::format("| {} | {} | {} | {} | {} |\n", l.name, number(l.z0 / c.diameter),
                          number(l.z1 / c.diameter), ids.empty() ? "–" : ids, number(n));
      }
    }
  }
  if (!a.notes.empty()) {
    md += "\n## Not computed\n\n";
    for (const auto& n : a.notes) md += "- " + n + "\n";
  }
  md +=
      "\nFiles: `analysis.h5` (every quantity, with units), `profiles.csv`, `scalars.csv`"
      ", `segregation.csv`, `tracked.csv`, `contact_angles.csv`; plots in `plots/`.\n";
  return md;
}

}  // namespace bedshear::analysis
