#include "render/AngleRose.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/Error.hpp"
#include "render/ColourMap.hpp"
#include "render/Overlay.hpp"
#include "render/Text.hpp"

namespace bedshear::render {

namespace {
constexpr double k_pi = 3.14159265358979323846;
constexpr int k_sub = 4;  // subsamples per pixel side: anti-aliased petal edges

double cell_size(int width, int picture_height, std::size_t count) {
  const double n = static_cast<double>(std::max<std::size_t>(count, 1));
  return std::floor(std::min(width / n, 0.45 * picture_height));
}

void check(const Rose& r) {
  const std::size_t n = r.angle_deg.size();
  if (n == 0 || r.frequency.size() != n)
    throw InputError("rose '" + r.label + "'",
                     fmt::format("{} angle bins and {} frequencies", n, r.frequency.size()),
                     "give one frequency per angle bin (an analysis' contact_angles group)");
  const double step = 360.0 / static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k)
    if (std::abs(r.angle_deg[k] - r.angle_deg[0] - static_cast<double>(k) * step) > 1e-6)
      throw InputError("rose '" + r.label + "'",
                       fmt::format("angle bin {} is at {} deg, not {} deg", k, r.angle_deg[k],
                                   r.angle_deg[0] + static_cast<double>(k) * step),
                       "give bin centres equally spaced over 360 deg");
}

// Coverage of the pixel (x, y) by the petals of r, each subsample inside the sector of its bin.
double petal_cover(const Rose& r, const RoseCell& c, double fmax, int x, int y) {
  const double step = 360.0 / static_cast<double>(r.angle_deg.size());
  int in = 0;
  for (int sy = 0; sy < k_sub; ++sy)
    for (int sx = 0; sx < k_sub; ++sx) {
      const double dx = x + (sx + 0.5) / k_sub - c.cx, dz = c.cy - (y + (sy + 0.5) / k_sub);
      const double rho = std::hypot(dx, dz);
      if (rho > c.radius) continue;
      const double phi = std::atan2(dz, dx) * 180 / k_pi;  // the paper's angle: up is +90
      const double u = (phi - r.angle_deg[0]) / step + 0.5;
      const auto n = static_cast<long long>(r.angle_deg.size());
      const long long b = ((static_cast<long long>(std::floor(u)) % n) + n) % n;
      if (rho <= c.radius * r.frequency[static_cast<std::size_t>(b)] / fmax) ++in;
    }
  return static_cast<double>(in) / (k_sub * k_sub);
}

void ring_and_axes(Image& img, const RoseCell& c, Pixel colour, double lw) {
  const int x0 = static_cast<int>(c.cx - c.radius - 2), x1 = static_cast<int>(c.cx + c.radius + 2);
  const int y0 = static_cast<int>(c.cy - c.radius - 2), y1 = static_cast<int>(c.cy + c.radius + 2);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double dx = x + 0.5 - c.cx, dy = y + 0.5 - c.cy;
      const double rho = std::hypot(dx, dy);
      const double ring = std::clamp(0.5 * lw + 0.5 - std::abs(rho - c.radius), 0.0, 1.0);
      const double axis =
          rho <= c.radius
              ? std::clamp(0.5 * lw + 0.5 - std::min(std::abs(dx), std::abs(dy)), 0.0, 1.0)
              : 0.0;
      img.blend(x, y, colour, static_cast<float>(std::max(ring, axis)));
    }
}
}  // namespace

int rose_strip_height(int width, int picture_height, std::size_t count) {
  return static_cast<int>(std::lround(1.18 * cell_size(width, picture_height, count)));
}

std::vector<RoseCell> rose_cells(int width, int picture_height, std::size_t count) {
  const double cell = cell_size(width, picture_height, count);
  const double left = 0.5 * (width - static_cast<double>(count) * cell);
  std::vector<RoseCell> cells;
  for (std::size_t k = 0; k < count; ++k)
    cells.push_back({left + (static_cast<double>(k) + 0.5) * cell, 0.52 * cell, 0.38 * cell});
  return cells;
}

Image with_roses(const Image& picture, const std::vector<Rose>& roses, const RenderOptions& o) {
  for (const Rose& r : roses) check(r);
  const int strip = rose_strip_height(picture.width, picture.height, roses.size());
  Image out(picture.width, picture.height + strip, to_pixel(o.background));
  std::copy(picture.rgb.begin(), picture.rgb.end(),
            out.rgb.begin() + 3 * static_cast<std::ptrdiff_t>(strip) * picture.width);
  const std::vector<RoseCell> cells = rose_cells(picture.width, picture.height, roses.size());
  const double cell = cell_size(picture.width, picture.height, roses.size());
  const Font font(std::max(9, static_cast<int>(std::lround(0.075 * cell * o.font_scale))));
  const Pixel text = ink(o.background);
  const Pixel guide = to_pixel(mix(o.background, {0.5f, 0.5f, 0.5f}, 0.5));
  const double lw = std::max(1.0, std::round(cell / 250));
  for (std::size_t k = 0; k < roses.size(); ++k) {
    const Rose& r = roses[k];
    const RoseCell& c = cells[k];
    ring_and_axes(out, c, guide, lw);
    const double fmax = *std::max_element(r.frequency.begin(), r.frequency.end());
    const Pixel colour = to_pixel(r.colour);
    if (fmax > 0)
      for (int y = static_cast<int>(c.cy - c.radius) - 1; y <= static_cast<int>(c.cy + c.radius);
           ++y)
        for (int x = static_cast<int>(c.cx - c.radius) - 1; x <= static_cast<int>(c.cx + c.radius);
             ++x)
          out.blend(x, y, colour, static_cast<float>(petal_cover(r, c, fmax, x, y)));
    const double a = font.ascent();
    font.draw(out, "0°", c.cx + c.radius + 0.25 * a, c.cy + 0.5 * a, text);
    font.draw(out, "90°", c.cx - 0.5 * font.width("90°"), c.cy - c.radius - 0.3 * a, text);
    if (!(fmax > 0))  // inside the empty ring: the label below keeps the cell's width
      font.draw(out, "no contacts", c.cx - 0.5 * font.width("no contacts"), c.cy - 0.35 * c.radius,
                text);
    font.draw(out, r.label, c.cx - 0.5 * font.width(r.label), c.cy + c.radius + 1.6 * a, text);
  }
  return out;
}

}  // namespace bedshear::render
