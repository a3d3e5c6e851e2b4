#pragma once
// The cost model's estimate as `bedshear run` prints it before a run and as `bedshear estimate`
// prints it (text, or JSON for a workflow's resources).
#include <string>

#include "scene/CostModel.hpp"

namespace bedshear::app {

// One line: "wall time ~ 3m12s (grains 1m40s, liquid and coupling 1m32s), peak memory ~ 48 MB".
std::string cost_summary(const CostEstimate& e);

std::string cost_json(const std::string& scene, const CostEstimate& e);

// This process's peak resident memory so far, bytes (0 when unknown).
double peak_resident_bytes();

}  // namespace bedshear::app
