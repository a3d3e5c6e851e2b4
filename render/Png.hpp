#pragma once
// PNG output through libpng: 8-bit RGB, no time stamp, so the same image gives the same bytes.
#include <cstdint>
#include <string>
#include <vector>

#include "render/Image.hpp"

namespace bedshear::render {

std::vector<std::uint8_t> encode_png(const Image& img);
// Throws IoError naming the path when it cannot be written.
void write_png(const Image& img, const std::string& path);

}  // namespace bedshear::render
