#pragma once
// Turns a validated Scene into a ready Simulation: grains placed, only the named effects built,
// the time step checked against every effect's stability bound.
#include <memory>
#include <string>
#include <vector>

#include "effects/Registry.hpp"
#include "scene/Scene.hpp"
#include "sim/Simulation.hpp"

namespace bedshear {

// Throws InputError for a scene that cannot run (e.g. dt above the stability bound, grains
// that do not fit their region). Accuracy warnings (dt above the recommended bound) go to
// `warnings`.
std::unique_ptr<Simulation> build_simulation(const Scene& scene, const EffectRegistry& registry,
                                             std::vector<std::string>& warnings);

}  // namespace bedshear
