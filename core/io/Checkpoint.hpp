#pragma once
// Checkpoints: the exact state of a Simulation (grains, clock, fluid fields, every effect's
// private state) in one HDF5 file, so that a restarted run continues bit-for-bit.
#include <string>
#include <vector>

#include "sim/Simulation.hpp"

namespace bedshear {

// What a checkpoint keeps of the scene that wrote it: the text, for the user, and the
// fingerprint (scene/Fingerprint.hpp) that a restart compares.
struct SceneRecord {
  std::string text;
  std::vector<std::string> fingerprint;
};

// Written atomically (temporary file, then rename).
void write_checkpoint(const std::string& path, const Simulation& sim, const SceneRecord& scene);
// Restores a Simulation built from the same scene; then call sim.resume(). Throws InputError
// naming the file (and the dataset, or the first scene line that differs) when the checkpoint
// is damaged, crafted, or of another scene; `sim` is then unusable.
void read_checkpoint(const std::string& path, const SceneRecord& scene, Simulation& sim);

}  // namespace bedshear
