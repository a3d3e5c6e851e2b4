#pragma once
// What a run writes and how often (from the scene's [output] section).
#include <string>

namespace bedshear {

struct OutputSettings {
  std::string folder = "out";
  double snapshot_interval = 0;    // s; 0: first and last only
  double timeseries_interval = 0;  // s; 0: every fluid step
  double checkpoint_interval = 0;  // s; 0: at the end only
  double progress_interval = 2;    // wall s between progress reports
};

}  // namespace bedshear
