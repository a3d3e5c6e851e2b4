#pragma once
// What the render tests share: an empty box, flat-shaded options without annotations (colours
// exact), 8-bit colours, near-equality of pixels and the pixel the camera projects a point to.
#include <cmath>
#include <cstdlib>

#include "render/Render.hpp"

namespace bedshear::render::test {

// A box with two species and no grains, at t = 1.5 s.
inline Snapshot empty_box(Vec3 hi = {0.1, 0.04, 0.03}) {
  Snapshot s;
  s.time = 1.5;
  s.species_names = {"large", "small"};
  s.box_lo = {0, 0, 0};
  s.box_hi = hi;
  return s;
}

inline RenderOptions flat_options(View v, int width = 640, int height = 360) {
  RenderOptions o;
  o.view = v;
  o.width = width;
  o.height = height;
  o.supersample = 2;
  o.shading = Shading::Flat;
  o.species_colours = {{0.8f, 0.2f, 0.1f}, {0.1f, 0.3f, 0.9f}};
  o.colour_bar = o.scale_bar = o.legend = o.time_label = false;
  return o;
}

inline Pixel to8(const Rgb& c) {
  return {static_cast<std::uint8_t>(std::lround(c[0] * 255)),
          static_cast<std::uint8_t>(std::lround(c[1] * 255)),
          static_cast<std::uint8_t>(std::lround(c[2] * 255))};
}

inline bool near(Pixel a, Pixel b, int tol = 1) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(int(a[k]) - int(b[k])) > tol) return false;
  return true;
}

inline Pixel pixel_at(const Image& img, const Camera& cam, Vec3 p) {
  const Vec3 q = cam.to_pixel(p);
  return img.at(static_cast<int>(q.x), static_cast<int>(q.y));
}

}  // namespace bedshear::render::test
