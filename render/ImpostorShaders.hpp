#pragma once
#include <string>
// GLSL of the ray-cast impostors. A sphere is a square in its front tangent plane covering its
// silhouette; a capsule is a box whose front faces cover it. The fragment shader intersects the
// view ray with the exact shape, shades it and writes its true depth, so shapes that overlap cut
// each other right; the depth is never nearer than the proxy's (depth_greater), so with the
// spheres sorted nearest first, hidden fragments are rejected before shading.
namespace bedshear::render::shaders {
extern const char* const sphere_vertex;
extern const char* const capsule_vertex;
extern const std::string sphere_fragment;
extern const std::string capsule_fragment;
}  // namespace bedshear::render::shaders
