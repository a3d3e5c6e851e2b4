#pragma once
// An off-screen OpenGL 4.5 core context (Mesa's llvmpipe through OSMesa) rendering into a
// client RGBA buffer: no display, no window system. One per Renderer; not copyable.
#include <cstdint>
#include <memory>
#include <vector>

namespace bedshear::render {

class OsMesaContext {
 public:
  // Throws Error when Mesa cannot give a 4.5 core context.
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // Makes the context current on its buffer, resized to width x height.
  void make_current(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  // RGBA8, rows bottom-up; valid after glFinish().
  const std::uint8_t* pixels() const { return buffer_.data(); }

 private:
  struct Handle;
  std::unique_ptr<Handle> ctx_;
  std::vector<std::uint8_t> buffer_;
  int width_ = 0, height_ = 0;
};

}  // namespace bedshear::render
