#include "render/ImpostorShaders.hpp"

#include <string>

namespace bedshear::render::shaders {

// clang-format off
const char* const sphere_vertex = R"GLSL(#version 330 core
layout(location = 0) in vec4 a_sphere;  // centre, radius
layout(location = 1) in vec3 a_colour;
layout(location = 2) in vec4 a_occlusion;  // A (world), S
uniform mat4 u_view;
uniform mat4 u_proj;
uniform int u_ortho;
out vec3 v_pos;
flat out vec4 v_sphere;
flat out vec3 v_colour;
flat out vec4 v_occlusion;  // A in view space, S
const vec2 k_quad[6] = vec2[6](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1),
                               vec2(-1, 1));
// A square in the sphere's front tangent plane, just covering its silhouette: every ray that
// hits the sphere crosses it first, so the hit is never nearer than the square (depth_greater).
void main() {
  vec3 c = (u_view * vec4(a_sphere.xyz, 1.0)).xyz;
  float r = a_sphere.w;
  vec3 w, u, v;
  float h;
  if (u_ortho == 1) {
    w = vec3(0.0, 0.0, -1.0);
    u = vec3(1.0, 0.0, 0.0);
    v = vec3(0.0, 1.0, 0.0);
    h = r;
  } else {
    float d = length(c);
    w = c / d;
    u = normalize(cross(w, abs(w.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
    v = cross(w, u);
    h = 1.0001 * (d - r) * r / sqrt(max(d * d - r * r, 1e-30));
  }
  vec2 q = k_quad[gl_VertexID];
  vec3 p = c - r * w + h * (q.x * u + q.y * v);
  v_pos = p;
  v_sphere = vec4(c, r);
  v_colour = a_colour;
  v_occlusion = vec4(mat3(u_view) * a_occlusion.xyz, a_occlusion.w);
  gl_Position = u_proj * vec4(p, 1.0);
}
)GLSL";

const char* const capsule_vertex = R"GLSL(#version 330 core
layout(location = 0) in vec4 a_end0;  // first end, radius
layout(location = 1) in vec3 a_end1;
layout(location = 2) in vec3 a_colour;
uniform mat4 u_view;
uniform mat4 u_proj;
out vec3 v_pos;
flat out vec4 v_end0;
flat out vec3 v_end1;
flat out vec3 v_colour;
const vec3 k_cube[36] = vec3[36](
    vec3(-1, -1, 1), vec3(-1, 1, 1), vec3(-1, 1, -1), vec3(-1, -1, 1), vec3(-1, 1, -1), vec3(-1, -1, -1),
    vec3(1, -1, -1), vec3(1, 1, -1), vec3(1, 1, 1), vec3(1, -1, -1), vec3(1, 1, 1), vec3(1, -1, 1),
    vec3(1, -1, -1), vec3(1, -1, 1), vec3(-1, -1, 1), vec3(1, -1, -1), vec3(-1, -1, 1), vec3(-1, -1, -1),
    vec3(-1, 1, -1), vec3(-1, 1, 1), vec3(1, 1, 1), vec3(-1, 1, -1), vec3(1, 1, 1), vec3(1, 1, -1),
    vec3(-1, 1, -1), vec3(1, 1, -1), vec3(1, -1, -1), vec3(-1, 1, -1), vec3(1, -1, -1), vec3(-1, -1, -1),
    vec3(-1, -1, 1), vec3(1, -1, 1), vec3(1, 1, 1), vec3(-1, -1, 1), vec3(1, 1, 1), vec3(-1, 1, 1));
void main() {
  vec3 a = a_end0.xyz, b = a_end1;
  float r = a_end0.w;
  vec3 axis = b - a;
  float len = length(axis);
  vec3 u = len > 0.0 ? axis / len : vec3(0.0, 0.0, 1.0);
  vec3 t = abs(u.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
  vec3 v = normalize(cross(u, t));
  vec3 w = cross(u, v);  // (u, v, w) right-handed keeps the winding
  vec3 c = k_cube[gl_VertexID];
  vec3 world = 0.5 * (a + b) + c.x * (0.5 * len + r) * u + c.y * r * v + c.z * r * w;
  vec4 p = u_view * vec4(world, 1.0);
  v_pos = p.xyz;
  v_end0 = vec4((u_view * vec4(a, 1.0)).xyz, r);
  v_end1 = (u_view * vec4(b, 1.0)).xyz;
  v_colour = a_colour;
  gl_Position = u_proj * p;
}
)GLSL";

// What both fragment shaders share: sRGB transfer, the view ray, the lighting, the depth write.
const char* const fragment_common = R"GLSL(out vec4 o_colour;
uniform mat4 u_proj;
uniform int u_ortho;
uniform int u_flat;

// Exact sRGB transfer: light in linear space, store sRGB.
vec3 to_linear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c));
}
vec3 to_srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

// The view ray through this fragment, in view space (camera at the origin looking along -z).
void view_ray(vec3 pos, out vec3 ro, out vec3 rd) {
  if (u_ortho == 1) {
    ro = vec3(pos.xy, 0.0);
    rd = vec3(0.0, 0.0, -1.0);
  } else {
    ro = vec3(0.0);
    rd = normalize(pos);
  }
}

// Key light from the upper left front, a dimmer fill from the right, hemispheric ambient, a
// soft highlight and a darkened rim that outlines each shape like an ink line.
vec3 shade(vec3 base, vec3 n, vec3 v, float ao) {
  if (u_flat == 1) return base;
  vec3 albedo = to_linear(base);
  vec3 key = normalize(vec3(-0.45, 0.70, 0.55));
  vec3 fill = normalize(vec3(0.70, -0.15, 0.70));
  float diffuse = 0.72 * max(dot(n, key), 0.0) + 0.20 * max(dot(n, fill), 0.0);
  float ambient = 0.16 + 0.10 * (0.5 + 0.5 * n.y);
  float spec = 0.18 * pow(max(dot(n, normalize(key + v)), 0.0), 48.0);
  vec3 c = albedo * (ambient * ao + diffuse * mix(1.0, ao, 0.6)) + vec3(spec * ao);
  float facing = max(dot(n, v), 0.0);
  c *= mix(0.30, 1.0, smoothstep(0.05, 0.32, facing));
  return to_srgb(c);
}

void write_depth(vec3 p) {
  vec4 clip = u_proj * vec4(p, 1.0);
  gl_FragDepth = 0.5 * (clip.z / clip.w) + 0.5;
}
)GLSL";

const std::string sphere_fragment = std::string(R"GLSL(#version 450 core
layout(depth_greater) out float gl_FragDepth;
in vec3 v_pos;
flat in vec4 v_sphere;
flat in vec3 v_colour;
flat in vec4 v_occlusion;
)GLSL") + fragment_common + R"GLSL(void main() {
  vec3 ro, rd;
  view_ray(v_pos, ro, rd);
  vec3 c = v_sphere.xyz;
  float r = v_sphere.w;
  ro += dot(c - ro, rd) * rd;  // start at the point nearest the centre: no cancellation
  vec3 oc = ro - c;
  float h = r * r - dot(oc, oc);
  if (h < 0.0) discard;
  vec3 p = ro - sqrt(h) * rd;
  vec3 n = (p - c) / r;
  write_depth(p);
  // First-order occlusion by the neighbours, S/4 + (n . A)/2 (AmbientOcclusion.hpp).
  float occ = max(0.25 * v_occlusion.w + 0.5 * dot(n, v_occlusion.xyz), 0.0);
  float ao = clamp(1.0 - occ, 0.3, 1.0);
  o_colour = vec4(shade(v_colour, n, -rd, ao), 1.0);
}
)GLSL";

const std::string capsule_fragment = std::string(R"GLSL(#version 450 core
layout(depth_greater) out float gl_FragDepth;
in vec3 v_pos;
flat in vec4 v_end0;
flat in vec3 v_end1;
flat in vec3 v_colour;
)GLSL") + fragment_common + R"GLSL(// Nearest hit of ro + t rd with a sphere (t may be negative: the ray starts mid-scene).
float sphere_hit(vec3 ro, vec3 rd, vec3 c, float r) {
  vec3 oc = ro - c;
  float b = dot(oc, rd);
  float h = b * b - (dot(oc, oc) - r * r);
  return h < 0.0 ? 1e30 : -b - sqrt(h);
}
void main() {
  vec3 ro, rd;
  view_ray(v_pos, ro, rd);
  vec3 a = v_end0.xyz, b = v_end1;
  float r = v_end0.w;
  ro += dot(0.5 * (a + b) - ro, rd) * rd;
  // A capsule is a cylinder body and two end spheres: the nearest of their hits.
  vec3 ba = b - a, oa = ro - a;
  float baba = dot(ba, ba), bard = dot(ba, rd), baoa = dot(ba, oa);
  float k2 = baba - bard * bard;
  float t = 1e30;
  if (k2 > 1e-6 * baba) {
    float k1 = baba * dot(oa, rd) - baoa * bard;
    float k0 = baba * dot(oa, oa) - baoa * baoa - r * r * baba;
    float h = k1 * k1 - k2 * k0;
    if (h >= 0.0) {
      float tb = (-k1 - sqrt(h)) / k2;
      float y = baoa + tb * bard;
      if (y > 0.0 && y < baba) t = tb;
    }
  }
  t = min(t, min(sphere_hit(ro, rd, a, r), sphere_hit(ro, rd, b, r)));
  if (t > 1e29) discard;
  vec3 p = ro + t * rd;
  float s = baba > 0.0 ? clamp(dot(p - a, ba) / baba, 0.0, 1.0) : 0.0;
  vec3 n = normalize(p - (a + s * ba));
  write_depth(p);
  o_colour = vec4(shade(v_colour, n, -rd, 1.0), 1.0);
}
)GLSL";
// clang-format on

}  // namespace bedshear::render::shaders
