#pragma once
// The entry points `bedshear render` calls. A Renderer owns one off-screen OpenGL context and
// its shaders, so a sequence of frames pays for them once. The image is rendered in tiles of at
// most 2048 x 2048 supersampled pixels and box-filtered down, so any size up to 4K at any
// supersampling fits in bounded memory.
#include <memory>

#include "io/Snapshot.hpp"
#include "render/Camera.hpp"
#include "render/Image.hpp"
#include "render/Marks.hpp"
#include "render/RenderOptions.hpp"

namespace bedshear::render {

class Renderer {
 public:
  Renderer();  // throws Error when OSMesa gives no 4.5 core context
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Image render(const Snapshot& s, const RenderOptions& o, const std::vector<MarkGroup>& marks = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One picture of one snapshot (a Renderer made and dropped).
Image render_snapshot(const Snapshot& s, const RenderOptions& o,
                      const std::vector<MarkGroup>& marks = {});

// The camera a render of (s, o) uses: world point -> output pixel. No OpenGL needed.
Camera view_camera(const Snapshot& s, const RenderOptions& o,
                   const std::vector<MarkGroup>& marks = {});

}  // namespace bedshear::render
