#include "render/ColourMap.hpp"

#include <algorithm>
#include <cmath>

#include "common/Error.hpp"
#include "common/Suggest.hpp"
#include "render/ColourMapData.hpp"

namespace bedshear::render {

namespace {
struct Named {
  const char* name;
  const float (*table)[3];
};
const Named k_maps[] = {{"viridis", k_viridis},
                        {"magma", k_magma},
                        {"inferno", k_inferno},
                        {"plasma", k_plasma},
                        {"cividis", k_cividis}};
constexpr int k_samples = 64;
}  // namespace

Rgb ColourMap::operator()(double t) const {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  if (reversed_) t = 1 - t;
  const double s = t * (k_samples - 1);
  const int i = std::min(static_cast<int>(s), k_samples - 2);
  const double f = s - i;
  Rgb c;
  for (int k = 0; k < 3; ++k)
    c[k] = static_cast<float>((1 - f) * table_[i][k] + f * table_[i + 1][k]);
  return c;
}

std::vector<std::string> colour_map_names() {
  std::vector<std::string> n;
  for (const auto& m : k_maps) n.push_back(m.name);
  for (const auto& m : k_maps) n.push_back(std::string(m.name) + "_r");
  return n;
}

ColourMap colour_map(const std::string& name) {
  const bool rev = name.size() > 2 && name.compare(name.size() - 2, 2, "_r") == 0;
  const std::string base = rev ? name.substr(0, name.size() - 2) : name;
  for (const auto& m : k_maps)
    if (base == m.name) return ColourMap(m.table, rev);
  throw InputError("render.colour_map",
                   "no colour map '" + name + "'" + did_you_mean(name, colour_map_names()),
                   "choose one of viridis, magma, inferno, plasma, cividis (add _r to reverse)");
}

Rgb mix(const Rgb& a, const Rgb& b, double f) {
  Rgb c;
  for (int k = 0; k < 3; ++k) c[k] = static_cast<float>((1 - f) * a[k] + f * b[k]);
  return c;
}

}  // namespace bedshear::render
