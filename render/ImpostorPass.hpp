#pragma once
// Draws DrawLayers' spheres and capsules as instanced ray-cast impostors (36 proxy vertices
// per instance, generated from gl_VertexID). Needs a current OpenGL 3.3+ core context.
#include <array>
#include <vector>

#include "render/Camera.hpp"
#include "render/DrawList.hpp"

namespace bedshear::render {

class ImpostorPass {
 public:
  ImpostorPass();  // compiles and links both programs; throws Error with the GLSL log
  ~ImpostorPass();
  ImpostorPass(const ImpostorPass&) = delete;
  ImpostorPass& operator=(const ImpostorPass&) = delete;

  // Positions are uploaded relative to `origin` (float precision near the scene).
  void upload(const std::vector<DrawLayer>& layers, const Vec3& origin);
  std::size_t layers() const { return buffers_.size(); }
  // view must already include the translation by `origin`.
  void draw(std::size_t layer, const Mat4& view, const Mat4& proj, bool ortho, bool flat) const;

 private:
  struct Buffers {
    unsigned sphere_vao = 0, capsule_vao = 0, sphere_vbo = 0, capsule_vbo = 0;
    int n_spheres = 0, n_capsules = 0;
  };
  void release();
  unsigned sphere_prog_ = 0, capsule_prog_ = 0;
  std::vector<Buffers> buffers_;
};

}  // namespace bedshear::render
