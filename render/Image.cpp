#include "render/Image.hpp"

#include <cmath>

namespace bedshear::render {

Image::Image(int w, int h, Pixel fill)
    : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3) {
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill[0];
    rgb[i + 1] = fill[1];
    rgb[i + 2] = fill[2];
  }
}

void Image::blend(int x, int y, Pixel c, float a) {
  if (!contains(x, y) || a <= 0) return;
  if (a > 1) a = 1;
  std::uint8_t* p = &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
  for (int k = 0; k < 3; ++k)
    p[k] = static_cast<std::uint8_t>(std::lround(p[k] + a * (c[k] - p[k])));
}

void downsample_tile(const std::uint8_t* rgba, int tile_w, int tile_h, int k, Image& out, int x0,
                     int y0, int w, int h) {
  const int n = k * k;
  for (int y = 0; y < h; ++y) {
    // Output row y (top-down) covers tile rows from the top, i.e. bottom-up rows tile_h-1-...
    for (int x = 0; x < w; ++x) {
      unsigned sum[3] = {0, 0, 0};
      for (int j = 0; j < k; ++j) {
        const int row = tile_h - 1 - (y * k + j);
        const std::uint8_t* p = rgba + 4 * (static_cast<std::size_t>(row) * tile_w + x * k);
        for (int i = 0; i < k; ++i, p += 4) {
          sum[0] += p[0];
          sum[1] += p[1];
          sum[2] += p[2];
        }
      }
      // Integer rounding keeps the result exact and the same on every machine.
      out.set(x0 + x, y0 + y,
              {static_cast<std::uint8_t>((sum[0] + n / 2) / n),
               static_cast<std::uint8_t>((sum[1] + n / 2) / n),
               static_cast<std::uint8_t>((sum[2] + n / 2) / n)});
    }
  }
}

}  // namespace bedshear::render
