#pragma once
// What makes two scenes the same run, as "name = value" lines of the validated scene with
// numbers to the last bit: a checkpoint stores them and --restart compares them, so a
// checkpoint of another scene (other materials, grains, effects or their keys, box, dt) is
// refused with the difference named. Left out, because a restart may change them: [run]
// end_time and max_steps, and everything in [output].
#include <cstdint>
#include <string>
#include <vector>

#include "io/Checkpoint.hpp"
#include "scene/Scene.hpp"

namespace bedshear {

std::vector<std::string> scene_fingerprint(const Scene& scene);

// The scene's text and fingerprint, as checkpoints keep them.
SceneRecord scene_record(const Scene& scene);

// FNV-1a over the lines: one number to print or compare at a glance.
std::uint64_t fingerprint_hash(const std::vector<std::string>& lines);

}  // namespace bedshear
