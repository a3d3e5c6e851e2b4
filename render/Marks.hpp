#pragma once
// Marked grains: groups of grain ids drawn in a group colour over the faded rest of the slab,
// wherever they lie in y (the paper's Fig. 7 tracks large grains by starting layer, its Fig. 8
// marks grains of three regions over the contact network). Plain data the caller fills, e.g.
// from an analysis' tracked grains; not a [render] key.
#include <cstdint>
#include <string>
#include <vector>

#include "io/Snapshot.hpp"
#include "render/RenderOptions.hpp"

namespace bedshear::render {

struct MarkGroup {
  std::string label;  // for the legend, e.g. "creep"
  Rgb colour{};
  std::vector<std::int64_t> ids;
};

// Per grain of the snapshot (in array order): the index of its group, -1 when unmarked. A grain
// in two groups takes the first. Throws InputError naming the first id not in the snapshot.
std::vector<int> mark_index(const GrainsSnapshot& g, const std::vector<MarkGroup>& marks);

}  // namespace bedshear::render
