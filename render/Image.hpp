#pragma once
// An 8-bit sRGB picture, top row first: what the renderer returns and write_png stores.
#include <array>
#include <cstdint>
#include <vector>

namespace bedshear::render {

using Pixel = std::array<std::uint8_t, 3>;

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3

  Image() = default;
  Image(int w, int h, Pixel fill = {255, 255, 255});

  Pixel at(int x, int y) const {
    const std::uint8_t* p = &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
    return {p[0], p[1], p[2]};
  }
  void set(int x, int y, Pixel c) {
    std::uint8_t* p = &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
    p[0] = c[0];
    p[1] = c[1];
    p[2] = c[2];
  }
  // Alpha-blends c over pixel (x, y) with coverage a in [0, 1]; ignores pixels outside.
  void blend(int x, int y, Pixel c, float a);
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
};

// Box-filters a k x k supersampled RGBA tile (rows bottom-up, as OpenGL reads them) into `out`
// at (x0, y0) (top-left origin), writing at most w x h output pixels.
void downsample_tile(const std::uint8_t* rgba, int tile_w, int tile_h, int k, Image& out, int x0,
                     int y0, int w, int h);

}  // namespace bedshear::render
