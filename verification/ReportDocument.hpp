#pragma once
// The verification report as one Markdown document: the summary table and the accuracy-cost
// overview first, the stability suite with the largest step each hard case holds at, then every
// case with its tables, their plots (relative paths, drawn by scripts/plot_report.py from
// results.json) and its checks.
#include <string>
#include <vector>

#include "verification/Catalogue.hpp"

namespace bedshear::verify {

// The plot of table `n` of a case, relative to the report's folder, or "" when the table has no
// error against wall time to plot (a wall-time column and an error column with at least two rows
// of positive time and finite, non-zero error).
std::string plot_path(const CaseResult& c, std::size_t n);

// The overview plot of every case: worst error / tolerance against wall time.
inline const char* kOverviewPlot = "plots/overview.png";

// Worst |error| / tolerance over a case's checks (above 1: failed; NaN when a check has none).
double worst_error_ratio(const CaseResult& c);

// The summary table: one row per case, in the catalogue's order: case, what it checks, result,
// worst error / tolerance, wall time. `titles` are the catalogue's titles of the cases run.
std::string summary_table(const std::vector<CaseResult>& results,
                          const std::vector<std::string>& titles);

// The accuracy-cost atlas of the bed (scripts/atlas.sh), relative to the report's folder: the
// report links it when the atlas has been run into that folder.
inline const char* kAtlasPage = "atlas/atlas.md";

// `with_atlas`: the report's folder holds kAtlasPage, which the report then points at.
std::string report_markdown(const std::vector<CaseResult>& results,
                            const std::vector<std::string>& titles, bool quick,
                            bool with_atlas = false);

}  // namespace bedshear::verify
