#pragma once
// Checkpoints: the exact state of a Simulation (grains, clock, fluid fields, every effect's
// private state) in one HDF5 file, so that a restarted run continues bit-for-bit.
#include <string>

#include "sim/TimeLoop.hpp"

namespace bedshear {

// Written atomically (temporary file, then rename). `scene_text` is stored for reference.
void write_checkpoint(const std::string& path, const Simulation& sim, const std::string& scene_text);
// Restores a Simulation built from the same scene; then call sim.resume(). Throws IoError when
// the checkpoint does not match the scene (other grain count, other effects, other grid).
void read_checkpoint(const std::string& path, Simulation& sim);

}  // namespace bedshear
