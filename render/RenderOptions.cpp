#include "render/RenderOptions.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/Error.hpp"
#include "common/ExactInteger.hpp"
#include "render/ColourMap.hpp"

namespace bedshear::render {

namespace {
const std::vector<std::string> k_views{"bed", "slab", "network", "highlight"};

Rgb rgb_from(const Vec3& v, const std::string& key) {
  for (int k = 0; k < 3; ++k)
    if (!(v[k] >= 0 && v[k] <= 1))
      throw InputError("render." + key, fmt::format("component {} is {}, outside [0, 1]", k, v[k]),
                       "give sRGB components in [0, 1], e.g. [1, 1, 1] for white");
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}
}  // namespace

std::string view_name(View v) {
  return k_views[static_cast<std::size_t>(v)];
}

SectionSchema options_schema() {
  std::vector<std::string> maps = colour_map_names();
  return {
      "render",
      "Off-screen images of a snapshot (OSMesa): bed, slab cut, contact network, highlighted "
      "grains; and frames for movies.",
      {
          choice("view", k_views,
                 "bed: whole bed by species (perspective); slab: grains in a slab seen along y; "
                 "network: the slab's contacts, width and colour by the normal force; highlight: "
                 "chosen "
                 "grains with their contacts")
              .def(std::string("bed")),
          integer("width", "image width in pixels").def(1920LL).range(16, 3840),
          integer("height", "image height in pixels").def(1080LL).range(16, 2160),
          integer("supersample", "anti-aliasing: render k times larger and box-filter down")
              .def(3LL)
              .range(1, 4),
          real("slab_y", "", "slab centre as a fraction of the box width (0: low y wall)")
              .def(0.5)
              .range(0, 1),
          real("slab_thickness", "m", "slab thickness; grains whose centres lie inside are shown")
              .def(0.005)
              .above(0),
          real_list("highlight", "-", "grain ids to highlight with their contacts (view highlight)")
              .def(std::vector<double>{}),
          choice("colour_map", maps, "colour map of the normal force; '_r' reverses it")
              .def(std::string("inferno_r")),
          vector3("background", "-", "background colour, sRGB in [0, 1]").def(Vec3{1, 1, 1}),
          real_list("species_colours", "-",
                    "sRGB triplets [r0, g0, b0, r1, ...] per species; empty: built-in palette")
              .def(std::vector<double>{}),
          choice("shading", {"lit", "flat"},
                 "lit: key and fill lights with outlines; flat: the exact colours, unlit")
              .def(std::string("lit")),
          boolean("ambient_occlusion",
                  "lit shading: darken each grain where its drawn neighbours hide the sky")
              .def(true),
          choice("projection", {"auto", "perspective", "orthographic"},
                 "auto: perspective for the bed view, orthographic along y otherwise")
              .def(std::string("auto")),
          real("camera_azimuth", "deg", "perspective camera direction about z, from +x")
              .def(-60.0)
              .range(-360, 360),
          real("camera_elevation", "deg", "perspective camera height above the x-y plane")
              .def(25.0)
              .range(-89, 89),
          real("contact_width", "", "radius of the strongest contact over the mean grain radius")
              .def(0.5)
              .above(0)
              .at_most(2),
          real(
              "force_max", "N",
              "top of the force colour bar; 0: the 98th percentile of the snapshot's normal forces")
              .def(0.0)
              .at_least(0),
          real("fade", "", "how far context grains are blended into the background")
              .def(0.72)
              .range(0, 1),
          boolean("colour_bar", "draw the normal-force colour bar when contacts are shown")
              .def(true),
          boolean("scale_bar", "draw a scale bar (orthographic views)").def(true),
          boolean("legend", "draw the species legend").def(true),
          boolean("time_label", "print the snapshot time in a corner").def(true),
          real("font_scale", "", "text size relative to 2.2 % of the image height")
              .def(1.0)
              .range(0.25, 4),
          real("t_begin", "s", "frames: first snapshot time rendered").def(0.0),
          real("t_end", "s", "frames: last snapshot time rendered (inf: up to the last)")
              .def(std::numeric_limits<double>::infinity())
              .or_infinity(),
          integer("fps", "frames: frames per second of the video").def(25LL).range(1, 240),
          boolean("video", "frames: encode frame_*.png to video.mp4 when ffmpeg is on PATH")
              .def(true),
      },
      {}};
}

RenderOptions options_from(const Params& p) {
  RenderOptions o;
  const std::string& v = p.text("view");
  for (std::size_t k = 0; k < k_views.size(); ++k)
    if (v == k_views[k]) o.view = static_cast<View>(k);
  o.width = static_cast<int>(p.integer("width"));
  o.height = static_cast<int>(p.integer("height"));
  o.supersample = static_cast<int>(p.integer("supersample"));
  o.slab_y = p.real("slab_y");
  o.slab_thickness = p.real("slab_thickness");
  for (double id : p.real_list("highlight")) {
    if (!is_grain_id(id))
      throw InputError("render.highlight", fmt::format("{} is not a grain id", id),
                       "give whole, non-negative grain ids, e.g. [12, 4031]");
    o.highlight.push_back(static_cast<std::int64_t>(id));
  }
  o.colour_map = p.text("colour_map");
  o.background = rgb_from(p.vector3("background"), "background");
  const auto& sc = p.real_list("species_colours");
  if (sc.size() % 3 != 0)
    throw InputError("render.species_colours",
                     fmt::format("{} numbers do not make RGB triplets", sc.size()),
                     "give three numbers in [0, 1] per species");
  for (std::size_t k = 0; k < sc.size(); k += 3)
    o.species_colours.push_back(rgb_from({sc[k], sc[k + 1], sc[k + 2]}, "species_colours"));
  o.shading = p.text("shading") == "flat" ? Shading::Flat : Shading::Lit;
  o.ambient_occlusion = p.boolean("ambient_occlusion");
  const std::string& pr = p.text("projection");
  o.projection = pr == "perspective"    ? Projection::Perspective
                 : pr == "orthographic" ? Projection::Orthographic
                                        : Projection::Auto;
  o.camera_azimuth = p.real("camera_azimuth");
  o.camera_elevation = p.real("camera_elevation");
  o.contact_width = p.real("contact_width");
  o.force_max = p.real("force_max");
  o.fade = p.real("fade");
  o.colour_bar = p.boolean("colour_bar");
  o.scale_bar = p.boolean("scale_bar");
  o.legend = p.boolean("legend");
  o.time_label = p.boolean("time_label");
  o.font_scale = p.real("font_scale");
  o.t_begin = p.real("t_begin");
  o.t_end = p.real("t_end");
  o.fps = static_cast<int>(p.integer("fps"));
  o.video = p.boolean("video");
  validate(o);
  return o;
}

void validate(const RenderOptions& o) {
  auto bad = [](const std::string& key, const std::string& what, const std::string& remedy) {
    throw InputError("render." + key, what, remedy);
  };
  if (o.width < 16 || o.width > 3840)
    bad("width", fmt::format("{} pixels is outside [16, 3840]", o.width), "use at most 4K");
  if (o.height < 16 || o.height > 2160)
    bad("height", fmt::format("{} pixels is outside [16, 2160]", o.height), "use at most 4K");
  if (o.supersample < 1 || o.supersample > 4)
    bad("supersample", fmt::format("{} is outside [1, 4]", o.supersample), "use 1 to 4");
  if (!(o.slab_thickness > 0))
    bad("slab_thickness", "must be positive", "give a thickness in m, e.g. 0.005");
  if (!(o.contact_width > 0)) bad("contact_width", "must be positive", "e.g. 0.5");
  if (!(o.t_end >= o.t_begin))
    bad("t_end", fmt::format("{} s is before t_begin = {} s", o.t_end, o.t_begin),
        "give t_end >= t_begin");
  if (o.view == View::Highlight && o.highlight.empty())
    bad("highlight", "the highlight view needs grain ids", "e.g. highlight = [12, 4031]");
  (void)colour_map(o.colour_map);  // throws for an unknown name
}

}  // namespace bedshear::render
