#pragma once
// Contact-angle roses (the paper's Fig. 8, top): the frequency of contacts by their angle around
// a grain, projected on the x-z plane with the paper's convention (analysis::contact_angle_xz:
// 0 deg downstream, +x, to the right; 90 deg straight up), drawn as a polar histogram, one
// circular sector per angle bin whose radius is the bin's frequency over the rose's largest.
// The roses sit in a row in a strip above a picture (the contact network below them).
#include <string>
#include <vector>

#include "render/Image.hpp"
#include "render/RenderOptions.hpp"

namespace bedshear::render {

struct Rose {
  std::string label;  // e.g. "creep"
  Rgb colour{};
  std::vector<double> angle_deg;  // bin centres, equally spaced over 360 deg
  std::vector<double> frequency;  // per bin, any scale (counts or frequencies)
};

// A rose's centre and outer radius in the output image (pixels, top-left origin).
struct RoseCell {
  double cx = 0, cy = 0, radius = 0;
};

// The strip above a picture `width` wide holding `count` roses: its height and the cells.
int rose_strip_height(int width, int picture_height, std::size_t count);
std::vector<RoseCell> rose_cells(int width, int picture_height, std::size_t count);

// The picture with the roses' strip on top (same width). A rose with no contacts is drawn as its
// empty circle with "no contacts" in its upper half. Throws InputError for a rose whose bins and
// frequencies differ in number or are not equally spaced over 360 deg.
Image with_roses(const Image& picture, const std::vector<Rose>& roses, const RenderOptions& o);

}  // namespace bedshear::render
