#pragma once
// What a picture shows and how: the `[render]` keys of a scene or of `bedshear render`.
// options_schema() documents every key once (for `bedshear info` and docs/render.md);
// options_from() turns validated Params into this plain struct.
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "common/Params.hpp"
#include "common/Schema.hpp"

namespace bedshear::render {

using Rgb = std::array<float, 3>;  // sRGB components in [0, 1]

enum class View {
  Bed,       // the whole bed, grains by species, perspective
  Slab,      // grains whose centres lie in a slab y0 +- t/2, seen along +y (the paper's Fig. 7)
  Network,   // the slab's contact network over faded grains, width and colour by |F_n|
  Highlight  // chosen grains, their partners and contacts over a faded slab (Fig. 8 insets)
};
enum class Projection { Auto, Perspective, Orthographic };
enum class Shading { Lit, Flat };

struct RenderOptions {
  View view = View::Bed;
  int width = 1920;
  int height = 1080;
  int supersample = 3;  // render k x larger and box-filter down

  double slab_y = 0.5;                  // slab centre, fraction of the box width (0: box_lo.y)
  double slab_thickness = 0.005;        // m
  std::vector<std::int64_t> highlight;  // grain ids

  std::string colour_map = "inferno_r";
  Rgb background{1.0f, 1.0f, 1.0f};
  std::vector<Rgb> species_colours;  // empty: the built-in palette
  Shading shading = Shading::Lit;
  bool ambient_occlusion = true;  // lit shading: darken grains by their neighbours
  Projection projection = Projection::Auto;
  double camera_azimuth = -60;   // deg, about z, from +x
  double camera_elevation = 25;  // deg above the x-y plane
  double contact_width = 0.5;    // radius of the strongest contact / mean grain radius
  double force_max = 0;          // N; 0: the 98th percentile of |F_n| in the picture
  double fade = 0.72;            // how far context grains are blended into the background

  bool colour_bar = true;
  bool scale_bar = true;
  bool legend = true;
  bool time_label = true;
  double font_scale = 1.0;

  // Frames for movies.
  double t_begin = 0;
  double t_end = std::numeric_limits<double>::infinity();
  int fps = 25;
  bool video = true;

  bool orthographic() const {
    return projection == Projection::Orthographic ||
           (projection == Projection::Auto && view != View::Bed);
  }
};

// Every key with unit, default, bounds and doc (section "render").
SectionSchema options_schema();
// From validated values; throws InputError naming the key for what bounds cannot express.
RenderOptions options_from(const Params& p);
// Checks a struct built in code (sizes, supersampling, colour ranges); throws InputError.
void validate(const RenderOptions& o);

std::string view_name(View v);

}  // namespace bedshear::render
