#pragma once
// Reads a TOML scene file and validates it against the scene and effect schemas. Every error is
// an InputError naming the file, line and key, with a remedy; nothing is built on failure.
#include <string>

#include "effects/Registry.hpp"
#include "scene/Scene.hpp"

namespace bedshear {

Scene read_scene(const std::string& path, const EffectRegistry& registry);
// The same from text; `name` stands for the file in messages.
Scene parse_scene(const std::string& text, const std::string& name, const EffectRegistry& registry);

}  // namespace bedshear
