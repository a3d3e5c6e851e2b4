#pragma once
// The files of `bedshear analyze` in its output folder (layout in docs/analysis.md):
//   analysis.h5   one dataset per quantity, each with its `unit` (and `doc`) attribute
//   profiles.csv, scalars.csv, segregation.csv, tracked.csv, contact_angles.csv
//   summary.md    the scalars with error bars, the fit, the method of the error bars, notes
// Every file is written whole or not at all (io/AtomicWrite.hpp).
#include <string>
#include <vector>

#include "analysis/BedAnalysis.hpp"

namespace bedshear::analysis {

// Returns the paths written.
std::vector<std::string> write_analysis(const BedAnalysis& a, const AnalysisOptions& o,
                                        const std::string& folder, const std::string& run);

// The summary's text (summary.md).
std::string summary_markdown(const BedAnalysis& a, const AnalysisOptions& o,
                             const std::string& run);

}  // namespace bedshear::analysis
