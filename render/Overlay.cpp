#include "render/Overlay.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "render/ColourMap.hpp"
#include "render/Text.hpp"

namespace bedshear::render {

Pixel to_pixel(const Rgb& c) {
  auto b = [](float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
  };
  return {b(c[0]), b(c[1]), b(c[2])};
}

Pixel ink(const Rgb& bg) {
  const double l = 0.2126 * bg[0] + 0.7152 * bg[1] + 0.0722 * bg[2];
  return l > 0.5 ? Pixel{25, 25, 30} : Pixel{235, 235, 235};
}

namespace {

// Axis-aligned rectangle with fractional (anti-aliased) edges.
void fill_rect(Image& img, double x0, double y0, double x1, double y1, Pixel c) {
  for (int y = static_cast<int>(std::floor(y0)); y < static_cast<int>(std::ceil(y1)); ++y) {
    const double cy = std::min(y1, y + 1.0) - std::max(y0, static_cast<double>(y));
    for (int x = static_cast<int>(std::floor(x0)); x < static_cast<int>(std::ceil(x1)); ++x) {
      const double cx = std::min(x1, x + 1.0) - std::max(x0, static_cast<double>(x));
      img.blend(x, y, c, static_cast<float>(cx * cy));
    }
  }
}

void disc(Image& img, double cx, double cy, double r, Pixel c) {
  for (int y = static_cast<int>(cy - r - 1); y <= static_cast<int>(cy + r + 1); ++y)
    for (int x = static_cast<int>(cx - r - 1); x <= static_cast<int>(cx + r + 1); ++x) {
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      img.blend(x, y, c, static_cast<float>(std::clamp(r - d + 0.5, 0.0, 1.0)));
    }
}

std::string format_tick(double v, double step) {
  int decimals = 0;
  while (decimals < 6 &&
         std::abs(step * std::pow(10, decimals) - std::round(step * std::pow(10, decimals))) > 1e-6)
    ++decimals;
  return fmt::format("{:.{}f}", v, decimals);
}
}  // namespace

double nice_below(double x) {
  if (!(x > 0)) return 1;
  const double p = std::pow(10, std::floor(std::log10(x)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= x * (1 + 1e-12)) return m * p;
  return p;
}

std::vector<double> nice_ticks(double top, int n) {
  // The 1, 2, 2.5, 5 x 10^k step whose count of whole intervals in [0, top] is nearest n.
  const double p = std::pow(10, std::floor(std::log10(top / n)));
  double step = p, best = 1e300;
  for (double decade : {0.1, 1.0, 10.0})
    for (double m : {1.0, 2.0, 2.5, 5.0}) {
      const double st = m * decade * p;
      const double miss = std::abs(std::floor(top / st * (1 + 1e-9)) - n);
      if (miss < best - 1e-12) {
        best = miss;
        step = st;
      }
    }
  std::vector<double> t;
  for (int k = 0; k * step <= top * (1 + 1e-9); ++k) t.push_back(k * step);
  return t;
}

std::pair<std::string, double> force_unit(double top) {
  if (top >= 1) return {"N", 1};
  if (top >= 1e-3) return {"mN", 1e-3};
  if (top >= 1e-6) return {"µN", 1e-6};
  return {"nN", 1e-9};
}

std::pair<std::string, double> length_unit(double length) {
  if (length >= 1) return {"m", 1};
  if (length >= 1e-2) return {"cm", 1e-2};
  if (length >= 1e-3) return {"mm", 1e-3};
  return {"µm", 1e-6};
}

Layout make_layout(const RenderOptions& o, const DrawList& dl) {
  Layout lay;
  const double H = o.height, W = o.width;
  lay.font_px = std::max(9, static_cast<int>(std::lround(0.022 * H * o.font_scale)));
  const double f = lay.font_px, m = std::round(0.035 * std::min(W, H));
  lay.time_label = o.time_label;
  lay.scale_bar = o.scale_bar && o.orthographic();
  lay.legend = o.legend && !dl.legend.empty();
  const double top = lay.time_label ? 1.8 * f : 0;
  const double bottom = (lay.scale_bar || lay.legend) ? 2.8 * f : 0;
  double right = 0;
  if (dl.shows_contacts && o.colour_bar) {
    const double bar_w = std::round(0.9 * f);
    right = bar_w + 6.0 * f;
    const double bar_h = std::max(4 * f, 0.62 * (H - 2 * m - top - bottom));
    lay.colour_bar = {W - m - right + 1.6 * f,
                      m + top + 0.5 * (H - 2 * m - top - bottom - bar_h) + f, bar_w, bar_h - f};
  }
  lay.content = {m, m + top, std::max(W - 2 * m - right, 8.0),
                 std::max(H - 2 * m - top - bottom, 8.0)};
  lay.bottom_baseline = H - m - 0.6 * f;
  return lay;
}

void draw_overlays(Image& img, const Layout& lay, const DrawList& dl, const Camera& cam,
                   double time, const RenderOptions& o, const Font& font) {
  const Pixel text = ink(o.background);
  const double f = lay.font_px;
  if (lay.time_label)
    font.draw(img, fmt::format("t = {:.3f} s", time), lay.content.x, lay.content.y - 0.7 * f, text);

  if (lay.colour_bar.w > 0) {
    const Rect& b = lay.colour_bar;
    const ColourMap cmap = colour_map(o.colour_map);
    for (int y = static_cast<int>(b.y); y < static_cast<int>(b.y + b.h); ++y) {
      const double t = 1 - (y + 0.5 - b.y) / b.h;
      const Pixel c = to_pixel(cmap(t));
      for (int x = static_cast<int>(b.x); x < static_cast<int>(b.x + b.w); ++x) img.set(x, y, c);
    }
    const double lw = std::max(1.0, std::round(f / 14));
    fill_rect(img, b.x - lw, b.y - lw, b.x + b.w + lw, b.y, text);
    fill_rect(img, b.x - lw, b.y + b.h, b.x + b.w + lw, b.y + b.h + lw, text);
    fill_rect(img, b.x - lw, b.y, b.x, b.y + b.h, text);
    fill_rect(img, b.x + b.w, b.y, b.x + b.w + lw, b.y + b.h, text);
    const auto [unit, scale] = force_unit(dl.force.top);
    const double top = dl.force.top / scale;
    const auto ticks = nice_ticks(top, 4);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : top;
    const bool mark_mean = dl.force.mean > 0 && dl.force.mean < dl.force.top;
    const double y_mean = b.y + b.h * (1 - dl.force.mean / dl.force.top);
    for (double v : ticks) {
      const double y = b.y + b.h * (1 - v / top);
      if (mark_mean && std::abs(y - y_mean) < 1.05 * f) continue;  // the mean's label wins
      fill_rect(img, b.x + b.w, y - 0.5 * lw, b.x + b.w + 0.35 * f, y + 0.5 * lw, text);
      font.draw(img, format_tick(v, step), b.x + b.w + 0.55 * f, y + 0.5 * font.ascent(), text);
    }
    if (mark_mean) {  // the strong/weak threshold, across the bar
      fill_rect(img, b.x - 0.2 * f, y_mean - 0.5 * lw, b.x + b.w + 0.35 * f, y_mean + 0.5 * lw,
                text);
      if (y_mean > b.y + 0.6 * f)  // else it would run into the title: the line alone
        font.draw(img, "⟨Fₙ⟩", b.x + b.w + 0.55 * f, y_mean + 0.5 * font.ascent(), text);
    }
    const std::string title = "|Fₙ| (" + unit + ")";
    font.draw(img, title, b.x, b.y - 0.9 * f, text);  // left-aligned: stays in its strip
  }

  double x_after_scale = lay.content.x;
  if (lay.scale_bar && cam.pixels_per_metre > 0) {
    const double len = nice_below(0.18 * lay.content.w / cam.pixels_per_metre);
    const double px = len * cam.pixels_per_metre;
    const auto [unit, scale] = length_unit(len);
    const std::string label = fmt::format("{:g} {}", len / scale, unit);
    const double x0 = lay.content.x, yb = lay.bottom_baseline - 1.25 * f;
    const double th = std::max(2.0, std::round(0.28 * f));
    fill_rect(img, x0, yb - th, x0 + px, yb, text);
    font.draw(img, label, x0 + 0.5 * px - 0.5 * font.width(label), lay.bottom_baseline, text);
    x_after_scale = x0 + std::max(px, font.width(label)) + 2 * f;
  }

  if (lay.legend) {
    // Right-aligned with the picture: a disc and a name per species.
    double total = 0;
    for (const auto& e : dl.legend) total += 1.4 * f + font.width(e.name) + 1.2 * f;
    double x = std::max(x_after_scale, lay.content.x + lay.content.w - total);
    const double yc = lay.bottom_baseline - 0.35 * font.ascent();
    for (const auto& e : dl.legend) {
      disc(img, x + 0.5 * f, yc, 0.5 * f, to_pixel(e.colour));
      font.draw(img, e.name, x + 1.4 * f, lay.bottom_baseline, text);
      x += 1.4 * f + font.width(e.name) + 1.2 * f;
    }
  }
}

}  // namespace bedshear::render
