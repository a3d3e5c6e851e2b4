#pragma once
// Named perceptually uniform colour maps (matplotlib's), sampled with linear interpolation.
#include <string>
#include <vector>

#include "render/RenderOptions.hpp"

namespace bedshear::render {

class ColourMap {
 public:
  ColourMap(const float (*table)[3], bool reversed) : table_(table), reversed_(reversed) {}
  // t in [0, 1] (clamped) -> sRGB.
  Rgb operator()(double t) const;

 private:
  const float (*table_)[3];
  bool reversed_;
};

// viridis, magma, inferno, plasma, cividis and their reversed '_r' variants.
std::vector<std::string> colour_map_names();
// Throws InputError naming render.colour_map for an unknown name.
ColourMap colour_map(const std::string& name);

// Mixes a towards b: (1 - f) a + f b, in sRGB (what "faded towards the background" means here).
Rgb mix(const Rgb& a, const Rgb& b, double f);

}  // namespace bedshear::render
