#pragma once
// A validated scene: plain data, no file format behind it. Built by read_scene (SceneReader)
// from a TOML file; turned into a Simulation by build_simulation (Build). Nothing downstream
// re-reads the file.
#include <string>
#include <vector>

#include "common/Params.hpp"
#include "grains/Generation.hpp"
#include "grains/Material.hpp"
#include "io/OutputSettings.hpp"
#include "sim/Domain.hpp"

namespace bedshear {

struct EffectConfig {
  std::string name;
  Params params;
};

struct RunConfig {
  double dt = 1e-6;           // DEM step, s
  int coupling_interval = 1;  // DEM steps per fluid step
  double end_time = 0;        // s
  long long max_steps = 0;    // fluid steps; 0: no limit
};

struct Scene {
  std::string file;  // where it came from, for messages
  std::string text;  // the file's text, stored with the output
  Domain domain;
  std::vector<Material> materials;
  std::vector<Species> species;
  std::vector<GrainBatch> batches;
  std::vector<int> batch_species;     // species index of each batch
  std::vector<EffectConfig> effects;  // in registry order, the [probes.NAME] last
  RunConfig run;
  OutputSettings output;

  bool has_effect(const std::string& name) const {
    for (const auto& e : effects)
      if (e.name == name) return true;
    return false;
  }
};

}  // namespace bedshear
