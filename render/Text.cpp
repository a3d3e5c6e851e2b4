#include "render/Text.hpp"

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <vector>

#include "common/Error.hpp"

namespace bedshear::render {

namespace {
std::vector<char32_t> decode_utf8(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : 4;
    char32_t cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
    for (int k = 1; k < len && i + static_cast<std::size_t>(k) < s.size(); ++k)
      cp = (cp << 6) | (static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]) & 0x3F);
    out.push_back(cp);
    i += static_cast<std::size_t>(len);
  }
  return out;
}

std::string find_font_file() {
  std::string file;
  if (!FcInit()) return file;
  FcPattern* pat = FcNameParse(reinterpret_cast<const FcChar8*>("DejaVu Sans:style=Book"));
  FcConfigSubstitute(nullptr, pat, FcMatchPattern);
  FcDefaultSubstitute(pat);
  FcResult res;
  if (FcPattern* match = FcFontMatch(nullptr, pat, &res)) {
    FcChar8* f = nullptr;
    if (FcPatternGetString(match, FC_FILE, 0, &f) == FcResultMatch && f)
      file = reinterpret_cast<const char*>(f);
    FcPatternDestroy(match);
  }
  FcPatternDestroy(pat);
  return file;
}
}  // namespace

struct Font::Impl {
  FT_Library lib = nullptr;
  FT_Face face = nullptr;
  ~Impl() {
    if (face) FT_Done_Face(face);
    if (lib) FT_Done_FreeType(lib);
  }
};

Font::Font(int pixel_size) : impl_(std::make_unique<Impl>()), size_(pixel_size) {
  const std::string file = find_font_file();
  if (FT_Init_FreeType(&impl_->lib) != 0) throw IoError("FreeType could not start");
  if (file.empty() || FT_New_Face(impl_->lib, file.c_str(), 0, &impl_->face) != 0)
    throw IoError("render: no font for the labels (looked for DejaVu Sans through fontconfig)" +
                  std::string("\n  remedy: apt-get install fonts-dejavu-core, or turn the labels "
                              "off (colour_bar, scale_bar, legend, time_label = false)"));
  FT_Set_Pixel_Sizes(impl_->face, 0, static_cast<FT_UInt>(pixel_size));
}

Font::~Font() = default;

double Font::width(const std::string& utf8) const {
  double w = 0;
  FT_UInt prev = 0;
  for (char32_t cp : decode_utf8(utf8)) {
    const FT_UInt gi = FT_Get_Char_Index(impl_->face, cp);
    if (prev && gi && FT_HAS_KERNING(impl_->face)) {
      FT_Vector k;
      FT_Get_Kerning(impl_->face, prev, gi, FT_KERNING_DEFAULT, &k);
      w += static_cast<double>(k.x) / 64;
    }
    if (FT_Load_Glyph(impl_->face, gi, FT_LOAD_DEFAULT) == 0)
      w += static_cast<double>(impl_->face->glyph->advance.x) / 64;
    prev = gi;
  }
  return w;
}

double Font::ascent() const {
  const FT_UInt gi = FT_Get_Char_Index(impl_->face, U'H');
  if (FT_Load_Glyph(impl_->face, gi, FT_LOAD_DEFAULT) != 0) return 0.7 * size_;
  return static_cast<double>(impl_->face->glyph->metrics.horiBearingY) / 64;
}

void Font::draw(Image& img, const std::string& utf8, double x, double y, Pixel colour) const {
  double pen = std::round(x);
  const int base = static_cast<int>(std::lround(y));
  FT_UInt prev = 0;
  for (char32_t cp : decode_utf8(utf8)) {
    const FT_UInt gi = FT_Get_Char_Index(impl_->face, cp);
    if (prev && gi && FT_HAS_KERNING(impl_->face)) {
      FT_Vector k;
      FT_Get_Kerning(impl_->face, prev, gi, FT_KERNING_DEFAULT, &k);
      pen += static_cast<double>(k.x) / 64;
    }
    prev = gi;
    if (FT_Load_Glyph(impl_->face, gi, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = impl_->face->glyph;
    const FT_Bitmap& bm = g->bitmap;
    const int x0 = static_cast<int>(std::lround(pen)) + g->bitmap_left, y0 = base - g->bitmap_top;
    for (unsigned r = 0; r < bm.rows; ++r)
      for (unsigned c = 0; c < bm.width; ++c) {
        const unsigned char a = bm.buffer[static_cast<int>(r) * bm.pitch + static_cast<int>(c)];
        if (a) img.blend(x0 + static_cast<int>(c), y0 + static_cast<int>(r), colour, a / 255.0f);
      }
    pen += static_cast<double>(g->advance.x) / 64;
  }
}

}  // namespace bedshear::render
