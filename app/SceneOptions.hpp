#pragma once
// Command-line options that change a scene, shared by `bedshear run` and `bedshear estimate`.
#include <optional>

#include "scene/Scene.hpp"

namespace bedshear::app {

// --end-time T instead of [run] end_time; throws InputError for a T that is not finite and > 0.
void apply_end_time(Scene& scene, const std::optional<double>& end_time);

}  // namespace bedshear::app
