#pragma once
// Where the picture and its annotations go, and the annotations themselves, drawn on the CPU at
// the final resolution: the |F_n| colour bar with ticks and the mean marked, a scale bar
// (orthographic views), the species legend and the time.
#include <string>
#include <vector>

#include "render/Camera.hpp"
#include "render/DrawList.hpp"
#include "render/Image.hpp"
#include "render/RenderOptions.hpp"

namespace bedshear::render {

class Font;

struct Layout {
  Rect content;     // the 3-D picture is fitted into this rectangle
  Rect colour_bar;  // the gradient itself (w = 0: none)
  int font_px = 0;
  double bottom_baseline = 0;  // baseline of the scale bar and legend labels
  bool scale_bar = false, legend = false, time_label = false;
};

Layout make_layout(const RenderOptions& o, const DrawList& dl);

// "Nice" tick values 1, 2, 2.5, 5 x 10^k covering [0, top] with about `n` intervals.
std::vector<double> nice_ticks(double top, int n);
// Largest 1, 2, 5 x 10^k not above `x`.
double nice_below(double x);
// A unit for a force magnitude: {"mN", 1e-3} for 0.0042 N, etc.
std::pair<std::string, double> force_unit(double top);
std::pair<std::string, double> length_unit(double length);

Pixel to_pixel(const Rgb& c);  // sRGB in [0, 1] -> 8 bit
// Ink that reads on the background: near-black on light, near-white on dark.
Pixel ink(const Rgb& background);

void draw_overlays(Image& img, const Layout& lay, const DrawList& dl, const Camera& cam,
                   double time, const RenderOptions& o, const Font& font);

}  // namespace bedshear::render
