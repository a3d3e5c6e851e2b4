#pragma once
// `bedshear export-liggghts`: a LIGGGHTS 3.8 deck of a DEM-only scene. The same grains (a
// `read_data` file of the grains the scene places at t = 0), materials, Hertz-Mindlin contact
// law with tangential history (LIGGGHTS `pair_style gran model hertz tangential history`, with
// `rolling_friction cdt` when a material has rolling friction), the walls as primitive planes of
// the wall material (LIGGGHTS's half-space convention), periodicity, gravity, step, end time, and
// dumps in the format `bedshear import` reads. What does not map is refused (docs/liggghts.md).
#include <string>
#include <vector>

#include "effects/Registry.hpp"
#include "scene/Scene.hpp"

namespace bedshear {

struct LiggghtsDeck {
  std::string deck;  // file name of the input deck in the folder (in.bedshear)
  std::string data;  // of the grains' data file (grains.data)
  std::size_t grains = 0;
  long long steps = 0;               // DEM steps of the run
  long long dump_every = 0;          // steps between dumps
  std::vector<std::string> species;  // atom type k + 1
};

// The deck's text and the grains' data file, written into `folder` (created). Throws InputError
// naming the effect or key of a scene that does not map, before anything is written.
LiggghtsDeck export_liggghts(const Scene& scene, const EffectRegistry& registry,
                             const std::string& folder);

// The refusals alone (used first by export_liggghts): liquid and probe effects, trajectories,
// clipped tensile forces, rigid walls, a lid whose speed changes, walls of several materials.
void check_liggghts_mappable(const Scene& scene, const EffectRegistry& registry);

}  // namespace bedshear
