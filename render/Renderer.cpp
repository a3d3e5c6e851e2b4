#include "render/Renderer.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "render/AmbientOcclusion.hpp"
#include "render/DrawList.hpp"
#include "render/Gl.hpp"
#include "render/ImpostorPass.hpp"
#include "render/OsMesaContext.hpp"
#include "render/Overlay.hpp"
#include "render/Text.hpp"

namespace bedshear::render {

namespace {
constexpr int k_max_tile = 2048;

// Nearest first: with the shaders' depth_greater layout, hidden fragments are rejected early.
void sort_front_to_back(std::vector<DrawLayer>& layers, const Mat4& view) {
  auto depth = [&](const Vec3& p) { return -apply(view, p)[2]; };
  for (DrawLayer& l : layers) {
    std::vector<std::pair<double, std::size_t>> key(l.spheres.size());
    for (std::size_t k = 0; k < key.size(); ++k) key[k] = {depth(l.spheres[k].centre), k};
    std::sort(key.begin(), key.end());
    std::vector<SphereInstance> sorted(key.size());
    for (std::size_t k = 0; k < key.size(); ++k) sorted[k] = l.spheres[key[k].second];
    l.spheres = std::move(sorted);
  }
}

Camera frame(const DrawList& dl, const Layout& lay, const RenderOptions& o) {
  return o.orthographic() ? orthographic_along_y(dl.bounds, lay.content, o.width, o.height)
                          : perspective_fit(dl.bounds, o.camera_azimuth, o.camera_elevation,
                                            lay.content, o.width, o.height);
}
}  // namespace

struct Renderer::Impl {
  OsMesaContext gl{k_max_tile, k_max_tile};
  ImpostorPass pass;
  std::map<int, std::unique_ptr<Font>> fonts;  // by pixel size

  const Font& font(int px) {
    auto& f = fonts[px];
    if (!f) f = std::make_unique<Font>(px);
    return *f;
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

Image render_snapshot(const Snapshot& s, const RenderOptions& o,
                      const std::vector<MarkGroup>& marks) {
  Renderer r;
  return r.render(s, o, marks);
}

Camera view_camera(const Snapshot& s, const RenderOptions& o, const std::vector<MarkGroup>& marks) {
  validate(o);
  const DrawList dl = build_draw_list(s, o, marks);
  return frame(dl, make_layout(o, dl), o);
}

Image Renderer::render(const Snapshot& s, const RenderOptions& o,
                       const std::vector<MarkGroup>& marks) {
  validate(o);
  DrawList dl = build_draw_list(s, o, marks);
  const Layout lay = make_layout(o, dl);
  const Camera cam = frame(dl, lay, o);
  sort_front_to_back(dl.layers, cam.view);
  if (o.shading == Shading::Lit && o.ambient_occlusion)
    for (DrawLayer& l : dl.layers) neighbour_occlusion(l.spheres);
  const Vec3 origin = dl.bounds.centre();
  const Mat4 view = cam.view * Mat4::translation(origin);

  const int k = o.supersample;
  const int tile = k * (k_max_tile / k);  // supersampled pixels, a multiple of k
  const int full_w = o.width * k, full_h = o.height * k;
  impl_->gl.make_current(tile, tile);
  impl_->pass.upload(dl.layers, origin);

  glViewport(0, 0, tile, tile);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glClearColor(o.background[0], o.background[1], o.background[2], 1);

  // The content rectangle in supersampled GL pixels (bottom-up).
  const Rect& c = lay.content;
  const int clip_x0 = static_cast<int>(std::floor(c.x)) * k;
  const int clip_x1 = static_cast<int>(std::ceil(c.x + c.w)) * k;
  const int clip_y0 = full_h - static_cast<int>(std::ceil(c.y + c.h)) * k;
  const int clip_y1 = full_h - static_cast<int>(std::floor(c.y)) * k;

  Image img(o.width, o.height);
  const int out_tile = tile / k;
  for (int ty = 0; ty * out_tile < o.height; ++ty)
    for (int tx = 0; tx * out_tile < o.width; ++tx) {
      // GL pixels run bottom-up: this tile's lowest supersampled row.
      const int y0_gl = full_h - (ty + 1) * tile;
      const Mat4 proj = tile_projection(cam.proj, full_w, full_h, tx * tile, y0_gl, tile, tile);
      glDisable(GL_SCISSOR_TEST);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      // The 3-D picture stays inside its rectangle (grains across a periodic edge are cut there,
      // and annotations keep clear space).
      const int sx0 = std::clamp(clip_x0 - tx * tile, 0, tile);
      const int sx1 = std::clamp(clip_x1 - tx * tile, 0, tile);
      const int sy0 = std::clamp(clip_y0 - y0_gl, 0, tile);
      const int sy1 = std::clamp(clip_y1 - y0_gl, 0, tile);
      glEnable(GL_SCISSOR_TEST);
      glScissor(sx0, sy0, sx1 - sx0, sy1 - sy0);
      for (std::size_t l = 0; l < impl_->pass.layers(); ++l) {
        if (l > 0) glClear(GL_DEPTH_BUFFER_BIT);  // each layer is drawn over the previous one
        impl_->pass.draw(l, view, proj, cam.ortho, o.shading == Shading::Flat);
      }
      glFinish();
      const int x0 = tx * out_tile, y0 = ty * out_tile;
      downsample_tile(impl_->gl.pixels(), tile, tile, k, img, x0, y0,
                      std::min(out_tile, o.width - x0), std::min(out_tile, o.height - y0));
    }

  const bool labels = lay.time_label || lay.scale_bar || lay.legend || lay.colour_bar.w > 0;
  if (labels) draw_overlays(img, lay, dl, cam, s.time, o, impl_->font(lay.font_px));
  return img;
}

}  // namespace bedshear::render
