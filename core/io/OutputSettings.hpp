#pragma once
// What a run writes and how often (from the scene's [output] section).
#include <cstdint>
#include <string>
#include <vector>

#include "common/Vec3.hpp"

namespace bedshear {

// Chosen grains recorded every `every` fluid steps into trajectories.h5 ([trajectories]).
struct TrajectorySettings {
  bool on = false;
  std::vector<std::int64_t> ids;  // grains by id
  bool region = false;            // also the grains whose centre lies in [lo, hi] at the start
  Vec3 lo, hi;                    // m
  long long every = 1;            // fluid steps between samples
};

struct OutputSettings {
  std::string folder = "out";
  double snapshot_interval = 0;    // s; 0: first and last only
  double timeseries_interval = 0;  // s; 0: every fluid step
  double checkpoint_interval = 0;  // s; 0: at the end only
  double progress_interval = 2;    // wall s between progress reports
  TrajectorySettings trajectories;
};

}  // namespace bedshear
