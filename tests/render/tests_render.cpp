// Pixel checks of the off-screen renderer: what is drawn where, how wide, and bit-for-bit
// repeatability. Snapshots are built in memory; flat shading makes colours exact.
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "common/Error.hpp"
#include "common/ParamCheck.hpp"
#include "render/DrawList.hpp"
#include "render/Overlay.hpp"
#include "render/Render.hpp"
#include "tests/Messages.hpp"
#include "tests/render/PixelChecks.hpp"
#include "tests/render/SyntheticBed.hpp"

using namespace bedshear;
using namespace bedshear::render;
using namespace bedshear::render::test;

namespace {

void add_grain(Snapshot& s, Vec3 p, double r, int species) {
  s.grains.id.push_back(static_cast<std::int64_t>(s.grains.id.size()));
  s.grains.position.push_back(p);
  s.grains.radius.push_back(r);
  s.grains.species.push_back(species);
}

void add_contact(Snapshot& s, std::int64_t i, std::int64_t j, double f) {
  const Vec3 a = s.grains.position[static_cast<std::size_t>(i)];
  const Vec3 b = s.grains.position[static_cast<std::size_t>(j)];
  s.contacts.i.push_back(i);
  s.contacts.j.push_back(j);
  s.contacts.point.push_back(0.5 * (a + b));
  s.contacts.force_normal.push_back((b - a) * (f / norm(b - a)));
  s.contacts.force_tangential.push_back({});
}

}  // namespace

TEST(Render, GrainHasItsSpeciesColourAtItsProjectedPixel) {
  Snapshot s = empty_box();
  add_grain(s, {0.02, 0.02, 0.008}, 0.0015, 0);
  add_grain(s, {0.07, 0.02, 0.011}, 0.0010, 1);
  const RenderOptions o = flat_options(View::Slab);
  const Image img = render_snapshot(s, o);
  const Camera cam = view_camera(s, o);
  ASSERT_EQ(img.width, 640);
  ASSERT_EQ(img.height, 360);
  EXPECT_TRUE(near(pixel_at(img, cam, s.grains.position[0]), to8(o.species_colours[0])));
  EXPECT_TRUE(near(pixel_at(img, cam, s.grains.position[1]), to8(o.species_colours[1])));
  // Orthographic along y: the image offset between the two equals their x-z offset times the
  // scale, x to the right and z up.
  const Vec3 p0 = cam.to_pixel(s.grains.position[0]), p1 = cam.to_pixel(s.grains.position[1]);
  EXPECT_NEAR(p1.x - p0.x, 0.05 * cam.pixels_per_metre, 1e-6);
  EXPECT_NEAR(p1.y - p0.y, -0.003 * cam.pixels_per_metre, 1e-6);
  // Just outside the small grain's rim: background.
  const Vec3 out = s.grains.position[1] + Vec3{0.0013, 0, 0};
  EXPECT_TRUE(near(pixel_at(img, cam, out), {255, 255, 255}));
}

TEST(Render, KeyLightFromUpperLeftMakesThatSideBrighter) {
  Snapshot s = empty_box();
  add_grain(s, {0.05, 0.02, 0.01}, 0.004, 0);
  RenderOptions o = flat_options(View::Slab);
  o.shading = Shading::Lit;
  const Image img = render_snapshot(s, o);
  const Camera cam = view_camera(s, o);
  auto lum = [](Pixel p) { return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]; };
  const Pixel ul = pixel_at(img, cam, {0.05 - 0.0016, 0.02, 0.01 + 0.0016});
  const Pixel lr = pixel_at(img, cam, {0.05 + 0.0016, 0.02, 0.01 - 0.0016});
  EXPECT_GT(lum(ul), lum(lr) + 20);
  const Pixel c = pixel_at(img, cam, s.grains.position[0]);
  EXPECT_GT(c[0], c[1] + 60);  // still reads as the species' red
}

TEST(Render, AmbientOcclusionDarkensAGrainAmongNeighbours) {
  Snapshot s = empty_box();
  const double r = 0.002;
  add_grain(s, {0.02, 0.02, 0.01}, r, 1);  // alone
  add_grain(s, {0.07, 0.02, 0.01}, r, 1);  // ringed by six in the x-z plane
  for (int k = 0; k < 6; ++k) {
    const double a = k * 3.14159265358979 / 3;
    add_grain(s, {0.07 + 2 * r * std::cos(a), 0.02, 0.01 + 2 * r * std::sin(a)}, r, 1);
  }
  RenderOptions o = flat_options(View::Slab);
  o.shading = Shading::Lit;
  auto lum = [](Pixel p) { return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]; };
  const Camera cam = view_camera(s, o);
  Renderer ren;
  const Image with = ren.render(s, o);
  o.ambient_occlusion = false;
  const Image without = ren.render(s, o);
  const double alone = lum(pixel_at(with, cam, s.grains.position[0]));
  const double ringed = lum(pixel_at(with, cam, s.grains.position[1]));
  // Each neighbour at 2r weighs (1/2)^2 = 1/4, so S = 6/4, A = 0 and ao = 1 - S/4 = 0.625 at
  // the centre. There the open light is ambient 0.21 + diffuse 0.54 and the occluded one
  // 0.21 ao + 0.54 (1 - 0.6 (1 - ao)) = 0.73 of it in linear light, about 0.87 after the sRGB
  // curve (0.73^(1/2.4)); channel mixing near the curve's linear toe moves that by a few %.
  EXPECT_GT(ringed, 0.80 * alone);
  EXPECT_LT(ringed, 0.90 * alone);
  EXPECT_NEAR(lum(pixel_at(without, cam, s.grains.position[1])),
              lum(pixel_at(without, cam, s.grains.position[0])), 1.0);
}

TEST(Render, StrongContactIsDrawnWiderThanWeak) {
  Snapshot s = empty_box();
  const double r = 0.002;
  add_grain(s, {0.03, 0.02, 0.006}, r, 1);
  add_grain(s, {0.03 + 2 * r, 0.02, 0.006}, r, 1);
  add_grain(s, {0.06, 0.02, 0.016}, r, 1);
  add_grain(s, {0.06 + 2 * r, 0.02, 0.016}, r, 1);
  add_contact(s, 0, 1, 9e-3);  // strong: above the mean (5 mN)
  add_contact(s, 2, 3, 1e-3);  // weak
  RenderOptions o = flat_options(View::Network);
  o.force_max = 10e-3;
  const Image img = render_snapshot(s, o);
  const Camera cam = view_camera(s, o);
  const DrawList dl = build_draw_list(s, o);
  ASSERT_EQ(dl.layers.size(), 2u);
  ASSERT_EQ(dl.layers[1].capsules.size(), 2u);
  // Count contact-coloured pixels down the column through each contact point.
  auto width_px = [&](const CapsuleInstance& c) {
    const Vec3 m = cam.to_pixel(0.5 * (c.a + c.b));
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      if (near(img.at(static_cast<int>(m.x), y), to8(c.colour), 2)) ++n;
    return n;
  };
  const CapsuleInstance strong = dl.layers[1].capsules[0], weak = dl.layers[1].capsules[1];
  const int ws = width_px(strong), ww = width_px(weak);
  EXPECT_GT(ws, 2 * ww);
  // Each is as wide as its radius says, to a pixel or two of anti-aliased edge.
  EXPECT_NEAR(ws, 2 * strong.radius * cam.pixels_per_metre, 2.0);
  EXPECT_NEAR(ww, 2 * weak.radius * cam.pixels_per_metre, 2.0);
  // Strong ones in full colour, weak ones faded towards the white background.
  auto sum = [](const Rgb& c) { return c[0] + c[1] + c[2]; };
  EXPECT_LT(sum(strong.colour), sum(weak.colour));
}

TEST(Render, SlabCutExcludesGrainsOutsideIt) {
  Snapshot s = empty_box();
  add_grain(s, {0.03, 0.020, 0.01}, 0.0015, 0);  // in the slab y = 0.02 +- 0.0025
  add_grain(s, {0.07, 0.030, 0.01}, 0.0015, 0);  // outside it
  const RenderOptions o = flat_options(View::Slab);
  const Image img = render_snapshot(s, o);
  const Camera cam = view_camera(s, o);
  EXPECT_TRUE(near(pixel_at(img, cam, s.grains.position[0]), to8(o.species_colours[0])));
  EXPECT_TRUE(near(pixel_at(img, cam, s.grains.position[1]), {255, 255, 255}));
  EXPECT_EQ(build_draw_list(s, o).layers[0].spheres.size(), 1u);
  const SlabRange slab = slab_range(s, o);
  EXPECT_DOUBLE_EQ(slab.lo, 0.02 - 0.0025);
  EXPECT_DOUBLE_EQ(slab.hi, 0.02 + 0.0025);
}

TEST(Render, SameInputGivesTheSameBytes) {
  render::testing::BedSpec spec;
  spec.grains = 1500;
  spec.box = {0.04, 0.02, 0.03};
  const Snapshot s = render::testing::synthetic_bed(spec);
  RenderOptions o;
  o.view = View::Network;
  o.width = 480;
  o.height = 270;
  o.supersample = 2;
  const Image a = render_snapshot(s, o);
  Renderer r;
  r.render(s, flat_options(View::Bed));  // a different picture in between
  const Image b = r.render(s, o);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(encode_png(a), encode_png(b));
}

TEST(Render, FourKRendersInTilesWithoutSeams) {
  Snapshot s = empty_box();
  add_grain(s, {0.05, 0.02, 0.015}, 0.012, 0);  // spans several 1024-pixel tiles
  RenderOptions o = flat_options(View::Slab);
  o.width = 3840;
  o.height = 2160;
  o.supersample = 2;
  const Image img = render_snapshot(s, o);
  ASSERT_EQ(img.width, 3840);
  ASSERT_EQ(img.height, 2160);
  const Camera cam = view_camera(s, o);
  const Vec3 c = cam.to_pixel(s.grains.position[0]);
  const int y = static_cast<int>(c.y);
  int run = 0;  // the species colour must run unbroken across the tile edges through the centre
  for (int x = 0; x < img.width; ++x)
    if (near(img.at(x, y), to8(o.species_colours[0]))) ++run;
  EXPECT_NEAR(run, 2 * 0.012 * cam.pixels_per_metre, 2.0);
  // Tiles are 1024 output pixels wide here: both sides of the edges inside the grain agree.
  const double r = 0.012 * cam.pixels_per_metre;
  ASSERT_LT(c.x - r, 2047);
  ASSERT_GT(c.x + r, 2049);
  EXPECT_TRUE(near(img.at(2047, y), to8(o.species_colours[0])));
  EXPECT_TRUE(near(img.at(2048, y), to8(o.species_colours[0])));
  ASSERT_LT(c.y - r, 1023);
  ASSERT_GT(c.y + r, 1025);
  EXPECT_TRUE(near(img.at(static_cast<int>(c.x), 1023), to8(o.species_colours[0])));
  EXPECT_TRUE(near(img.at(static_cast<int>(c.x), 1024), to8(o.species_colours[0])));
}

TEST(Render, EmptyOrBoxlessSnapshotsStillRender) {
  Snapshot s = empty_box();
  const RenderOptions o = flat_options(View::Network);
  const Image blank = render_snapshot(s, o);
  for (std::size_t k = 0; k < blank.rgb.size(); ++k) ASSERT_EQ(blank.rgb[k], 255) << k;
  s.box_hi = s.box_lo;  // no box given: the grains are framed instead
  add_grain(s, {0.01, 0.02, 0.01}, 0.001, 1);
  const Image img = render_snapshot(s, flat_options(View::Slab));
  const Camera cam = view_camera(s, flat_options(View::Slab));
  EXPECT_TRUE(near(pixel_at(img, cam, s.grains.position[0]), to8(o.species_colours[1])));
}

TEST(Render, PeriodicContactIsDrawnAsTwoShortPieces) {
  Snapshot s = empty_box();
  add_grain(s, {0.0010, 0.02, 0.01}, 0.0015, 0);
  add_grain(s, {0.0985, 0.02, 0.01}, 0.0015, 0);  // touching across x = 0 = 0.1
  add_contact(s, 0, 1, 1e-3);
  s.contacts.point[0] = {0.0, 0.02, 0.01};
  const DrawList dl = build_draw_list(s, flat_options(View::Network));
  ASSERT_EQ(dl.layers[1].capsules.size(), 2u);
  for (const auto& c : dl.layers[1].capsules) EXPECT_NEAR(norm(c.b - c.a), 0.0025, 1e-12);
}

TEST(Render, HighlightShowsChosenGrainsAndTheirPartners) {
  Snapshot s = empty_box();
  add_grain(s, {0.05, 0.02, 0.01}, 0.0015, 0);
  add_grain(s, {0.0525, 0.02, 0.0115}, 0.001, 1);
  add_grain(s, {0.08, 0.02, 0.01}, 0.001, 1);  // not in contact: context or left out
  add_contact(s, 0, 1, 2e-3);
  RenderOptions o = flat_options(View::Highlight);
  o.highlight = {0};
  const DrawList dl = build_draw_list(s, o);
  ASSERT_EQ(dl.layers.size(), 4u);              // context, partners, chosen, contacts
  EXPECT_EQ(dl.layers[1].spheres.size(), 1u);   // grain 1, the partner
  EXPECT_EQ(dl.layers[2].spheres.size(), 1u);   // grain 0, drawn over its partners
  EXPECT_EQ(dl.layers[3].capsules.size(), 1u);  // their contact
  const Image img = render_snapshot(s, o);
  const Camera cam = view_camera(s, o);
  EXPECT_TRUE(near(pixel_at(img, cam, {0.0495, 0.02, 0.0095}), to8(o.species_colours[0])));
  o.highlight = {99};
  EXPECT_THROW(build_draw_list(s, o), InputError);
  // One id of several missing is refused too, named: the picture would not show it.
  o.highlight = {0, 99};
  const std::string m = bedshear::test::message_of([&] { build_draw_list(s, o); });
  EXPECT_TRUE(bedshear::test::has(m, "grain id 99 is not in the snapshot")) << m;
}

TEST(Render, PngRoundTripKeepsThePixels) {
  Image img(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x)
      img.set(x, y, {static_cast<std::uint8_t>(30 * x), static_cast<std::uint8_t>(50 * y), 7});
  const auto path = std::filesystem::temp_directory_path() / "bedshear_render_roundtrip.png";
  write_png(img, path.string());
  png_image pi{};
  pi.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&pi, path.c_str()));
  pi.format = PNG_FORMAT_RGB;
  std::vector<std::uint8_t> back(PNG_IMAGE_SIZE(pi));
  ASSERT_TRUE(png_image_finish_read(&pi, nullptr, back.data(), 0, nullptr));
  EXPECT_EQ(back, img.rgb);
  std::filesystem::remove(path);
  EXPECT_THROW(write_png(img, "/nonexistent-dir/x.png"), IoError);
}

TEST(Render, FramesAreNumberedInOrderWithinTheTimeRange) {
  std::vector<Snapshot> snaps;
  for (int k = 0; k < 4; ++k) {
    Snapshot s = empty_box();
    s.time = 0.5 * k;
    add_grain(s, {0.02 + 0.02 * k, 0.02, 0.01}, 0.002, 0);
    snaps.push_back(s);
  }
  RenderOptions o = flat_options(View::Slab);
  o.width = 64;
  o.height = 36;
  o.t_begin = 0.4;
  o.t_end = 1.0;
  const auto dir = std::filesystem::temp_directory_path() / "bedshear_render_frames";
  std::filesystem::remove_all(dir);
  const FramesResult r = render_frames(
      snaps.size(), [&](std::size_t k) { return snaps[k]; }, o, dir.string());
  ASSERT_EQ(r.frames.size(), 2u);  // t = 0.5 and 1.0
  EXPECT_EQ(std::filesystem::path(r.frames[0]).filename(), "frame_000000.png");
  EXPECT_EQ(std::filesystem::path(r.frames[1]).filename(), "frame_000001.png");
  for (const auto& f : r.frames) EXPECT_TRUE(std::filesystem::exists(f));
  if (find_on_path("ffmpeg").empty())
    EXPECT_TRUE(r.video.empty()) << r.message;
  else
    EXPECT_TRUE(std::filesystem::exists(r.video)) << r.message;
  std::filesystem::remove_all(dir);
}

TEST(RenderOptions, SchemaDefaultsMatchTheStructAndBadValuesNameTheKey) {
  const RenderOptions d;
  const RenderOptions o = options_from(Params::defaults(options_schema()));
  EXPECT_EQ(o.view, d.view);
  EXPECT_EQ(o.width, d.width);
  EXPECT_EQ(o.height, d.height);
  EXPECT_EQ(o.supersample, d.supersample);
  EXPECT_EQ(o.slab_y, d.slab_y);
  EXPECT_EQ(o.slab_thickness, d.slab_thickness);
  EXPECT_EQ(o.colour_map, d.colour_map);
  EXPECT_EQ(o.background, d.background);
  EXPECT_EQ(o.contact_width, d.contact_width);
  EXPECT_EQ(o.fade, d.fade);
  EXPECT_EQ(o.camera_azimuth, d.camera_azimuth);
  EXPECT_EQ(o.camera_elevation, d.camera_elevation);
  EXPECT_EQ(o.t_end, d.t_end);
  for (const auto& p : options_schema().params) {
    EXPECT_FALSE(p.doc.empty()) << p.key;
    // Each default is a value the reader accepts (t_end's inf among them).
    if (p.default_value) {
      EXPECT_NO_THROW(check_param(options_schema(), p.key, *p.default_value)) << p.key;
    }
  }

  RenderOptions bad;
  bad.width = 5000;
  try {
    validate(bad);
    FAIL() << "no error for width 5000";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "render.width");
  }
  bad = {};
  bad.colour_map = "viridiss";
  EXPECT_THROW(validate(bad), InputError);
  Params p = Params::defaults(options_schema());
  p.set("species_colours", std::vector<double>{1, 0});
  EXPECT_THROW(options_from(p), InputError);
  // Ids are whole numbers below 2^53: 1e300 is not one (and no integer holds it).
  p = Params::defaults(options_schema());
  p.set("highlight", std::vector<double>{1e300});
  const std::string m = bedshear::test::message_of([&] { options_from(p); });
  EXPECT_TRUE(bedshear::test::has(m, "is not a grain id")) << m;
}

TEST(RenderOptions, NiceTicksAndUnits) {
  EXPECT_EQ(nice_ticks(23.7, 4), (std::vector<double>{0, 5, 10, 15, 20}));
  EXPECT_EQ(nice_ticks(1.0, 4), (std::vector<double>{0, 0.25, 0.5, 0.75, 1.0}));
  EXPECT_DOUBLE_EQ(nice_below(0.0183), 0.01);
  EXPECT_DOUBLE_EQ(nice_below(0.0061), 0.005);
  EXPECT_EQ(force_unit(0.0042).first, "mN");
  EXPECT_EQ(length_unit(0.005).first, "mm");
}

TEST(RenderOptions, ForceScaleIsTheMeanAndThe98thPercentile) {
  Snapshot s = empty_box();
  for (int k = 0; k < 101; ++k) add_grain(s, {0.001 * k, 0.02, 0.01}, 0.0005, 1);
  for (int k = 0; k < 100; ++k) add_contact(s, k, k + 1, 1e-3 * (k + 1));  // 1 ... 100 mN
  const ForceScale fs = force_scale(s, RenderOptions{});
  EXPECT_NEAR(fs.mean, 50.5e-3, 1e-12);
  EXPECT_NEAR(fs.top, 1e-3 * (1 + 0.98 * 99), 1e-12);  // type-7 quantile of 1..100
}
