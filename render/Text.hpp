#pragma once
// Anti-aliased text for labels, through FreeType with DejaVu Sans (found by fontconfig).
// FreeType's grey-level glyphs at the final resolution read well in print; a bitmap font would
// not scale from 640 px to 4K.
#include <memory>
#include <string>

#include "render/Image.hpp"

namespace bedshear::render {

class Font {
 public:
  // Throws IoError with a remedy when no DejaVu Sans (or fallback sans) file is installed.
  explicit Font(int pixel_size);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  int pixel_size() const { return size_; }
  // Advance width of UTF-8 text in pixels.
  double width(const std::string& utf8) const;
  double ascent() const;  // pixels above the baseline of a capital letter
  // Draws UTF-8 text with its baseline starting at (x, y) (pixels, top-left origin).
  void draw(Image& img, const std::string& utf8, double x, double y, Pixel colour) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int size_;
};

}  // namespace bedshear::render
