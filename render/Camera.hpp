#pragma once
// View and projection matrices (double precision on the CPU, column-major like OpenGL) and the
// two framings the views use: orthographic along +y (x right, z up; the paper's Fig. 7) and a
// perspective camera fitted exactly around a box.
#include <array>

#include "common/Vec3.hpp"

namespace bedshear::render {

struct Mat4 {
  std::array<double, 16> m{};  // column-major: m[col * 4 + row]
  static Mat4 identity();
  static Mat4 translation(const Vec3& t);
  double& operator()(int row, int col) { return m[col * 4 + row]; }
  double operator()(int row, int col) const { return m[col * 4 + row]; }
  std::array<float, 16> to_float() const;
};
Mat4 operator*(const Mat4& a, const Mat4& b);
// a * (p, w) for a point (w = 1): returns (x, y, z, w).
std::array<double, 4> apply(const Mat4& a, const Vec3& p);

struct Box3 {
  Vec3 lo, hi;
  Vec3 centre() const { return 0.5 * (lo + hi); }
};

// A pixel rectangle of the output image, top-left origin.
struct Rect {
  double x = 0, y = 0, w = 0, h = 0;
};

struct Camera {
  Mat4 view, proj;
  bool ortho = true;
  int width = 0, height = 0;    // output image in pixels
  double pixels_per_metre = 0;  // orthographic only

  // World point -> output pixel (x right, y down; pixel centres at +0.5) and NDC depth.
  Vec3 to_pixel(const Vec3& p) const;
};

// Looking along +y with z up: `content`'s x-z extent fills `content_px` (aspect kept, centred).
Camera orthographic_along_y(const Box3& content, const Rect& content_px, int width, int height);
// Looking at `content` from azimuth/elevation (deg); its 8 corners exactly fill `content_px`
// in the tighter direction. Vertical field of view about 30 degrees.
Camera perspective_fit(const Box3& content, double azimuth_deg, double elevation_deg,
                       const Rect& content_px, int width, int height);

// The projection that renders tile [x0, x0 + tw) x [y0, y0 + th) (GL pixels, bottom-up) of a
// full_w x full_h image into a tw x th viewport.
Mat4 tile_projection(const Mat4& proj, int full_w, int full_h, int x0, int y0, int tw, int th);

}  // namespace bedshear::render
