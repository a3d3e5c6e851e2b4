#include "render/Camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bedshear::render {

Mat4 Mat4::identity() {
  Mat4 a;
  for (int i = 0; i < 4; ++i) a(i, i) = 1;
  return a;
}

Mat4 Mat4::translation(const Vec3& t) {
  Mat4 a = identity();
  a(0, 3) = t.x;
  a(1, 3) = t.y;
  a(2, 3) = t.z;
  return a;
}

std::array<float, 16> Mat4::to_float() const {
  std::array<float, 16> f;
  for (int i = 0; i < 16; ++i) f[i] = static_cast<float>(m[i]);
  return f;
}

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 c;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a(i, k) * b(k, j);
      c(i, j) = s;
    }
  return c;
}

std::array<double, 4> apply(const Mat4& a, const Vec3& p) {
  std::array<double, 4> r{};
  for (int i = 0; i < 4; ++i) r[i] = a(i, 0) * p.x + a(i, 1) * p.y + a(i, 2) * p.z + a(i, 3);
  return r;
}

Vec3 Camera::to_pixel(const Vec3& p) const {
  const auto c = apply(proj * view, p);
  const double x = c[0] / c[3], y = c[1] / c[3], z = c[2] / c[3];
  return {0.5 * (x + 1) * width, 0.5 * (1 - y) * height, z};
}

namespace {
// Rows: right, up, back (-forward); eye at `eye`.
Mat4 look_along(const Vec3& eye, const Vec3& forward, const Vec3& up_hint) {
  const Vec3 f = forward / norm(forward);
  Vec3 r = cross(f, up_hint);
  r = r / norm(r);
  const Vec3 u = cross(r, f);
  Mat4 v = Mat4::identity();
  const Vec3 rows[3] = {r, u, -f};
  for (int i = 0; i < 3; ++i) {
    v(i, 0) = rows[i].x;
    v(i, 1) = rows[i].y;
    v(i, 2) = rows[i].z;
    v(i, 3) = -dot(rows[i], eye);
  }
  return v;
}

Mat4 ortho(double l, double r, double b, double t, double n, double f) {
  Mat4 p = Mat4::identity();
  p(0, 0) = 2 / (r - l);
  p(1, 1) = 2 / (t - b);
  p(2, 2) = -2 / (f - n);
  p(0, 3) = -(r + l) / (r - l);
  p(1, 3) = -(t + b) / (t - b);
  p(2, 3) = -(f + n) / (f - n);
  return p;
}

Mat4 frustum(double l, double r, double b, double t, double n, double f) {
  Mat4 p;
  p(0, 0) = 2 * n / (r - l);
  p(1, 1) = 2 * n / (t - b);
  p(0, 2) = (r + l) / (r - l);
  p(1, 2) = (t + b) / (t - b);
  p(2, 2) = -(f + n) / (f - n);
  p(3, 2) = -1;
  p(2, 3) = -2 * f * n / (f - n);
  return p;
}

// Extends the window [u0, u1] x [v0, v1] (content units) that maps onto `content_px` so that it
// maps onto the whole image instead, keeping the scale equal in both directions.
struct Window {
  double l, r, b, t, scale;  // scale: pixels per content unit
};
Window fit_window(double u0, double u1, double v0, double v1, const Rect& px, int width,
                  int height) {
  const double du = std::max(u1 - u0, 1e-300), dv = std::max(v1 - v0, 1e-300);
  const double s = std::min(px.w / du, px.h / dv);
  const double uc = 0.5 * (u0 + u1), vc = 0.5 * (v0 + v1);
  const double pxc = px.x + 0.5 * px.w, pyc = px.y + 0.5 * px.h;  // pixel of (uc, vc)
  return {uc - pxc / s, uc + (width - pxc) / s, vc - (height - pyc) / s, vc + pyc / s, s};
}
}  // namespace

Camera orthographic_along_y(const Box3& content, const Rect& content_px, int width, int height) {
  const double depth = std::max({content.hi.x - content.lo.x, content.hi.y - content.lo.y,
                                 content.hi.z - content.lo.z, 1e-9});
  const Vec3 eye{0, content.lo.y - depth, 0};
  Camera c;
  c.ortho = true;
  c.width = width;
  c.height = height;
  c.view = look_along(eye, {0, 1, 0}, {0, 0, 1});
  // In view space x is world x and y is world z.
  const Window w =
      fit_window(content.lo.x, content.hi.x, content.lo.z, content.hi.z, content_px, width, height);
  c.proj = ortho(w.l, w.r, w.b, w.t, 0.25 * depth, 3 * depth);
  c.pixels_per_metre = w.scale;
  return c;
}

Camera perspective_fit(const Box3& content, double azimuth_deg, double elevation_deg,
                       const Rect& content_px, int width, int height) {
  const double az = azimuth_deg * std::numbers::pi / 180,
               el = elevation_deg * std::numbers::pi / 180;
  const Vec3 to_eye{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  const Vec3 ctr = content.centre();
  const double radius = 0.5 * norm(content.hi - content.lo);
  const double half_fov = 15 * std::numbers::pi / 180;
  const double dist = radius / std::sin(half_fov);
  Camera c;
  c.ortho = false;
  c.width = width;
  c.height = height;
  c.view = look_along(ctr + dist * to_eye, -to_eye, {0, 0, 1});
  // The corners' tangent-plane extents (x / -z, y / -z) give the tightest window.
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (int k = 0; k < 8; ++k) {
    const Vec3 p{k & 1 ? content.hi.x : content.lo.x, k & 2 ? content.hi.y : content.lo.y,
                 k & 4 ? content.hi.z : content.lo.z};
    const auto q = apply(c.view, p);
    u0 = std::min(u0, q[0] / -q[2]);
    u1 = std::max(u1, q[0] / -q[2]);
    v0 = std::min(v0, q[1] / -q[2]);
    v1 = std::max(v1, q[1] / -q[2]);
  }
  const Window w = fit_window(u0, u1, v0, v1, content_px, width, height);
  const double n = 0.1 * dist, f = 3 * dist;
  c.proj = frustum(w.l * n, w.r * n, w.b * n, w.t * n, n, f);
  return c;
}

Mat4 tile_projection(const Mat4& proj, int full_w, int full_h, int x0, int y0, int tw, int th) {
  // NDC of the full image -> NDC of the tile: x' = sx x + ox (applied in clip space).
  const double sx = static_cast<double>(full_w) / tw, sy = static_cast<double>(full_h) / th;
  Mat4 t = Mat4::identity();
  t(0, 0) = sx;
  t(1, 1) = sy;
  t(0, 3) = sx - 1 - 2.0 * x0 / tw;
  t(1, 3) = sy - 1 - 2.0 * y0 / th;
  return t * proj;
}

}  // namespace bedshear::render
