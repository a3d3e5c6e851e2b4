// Pixel checks of the paper's figure elements: marked grains (Fig. 7) over the faded slab, and
// contact-angle roses (Fig. 8) whose petals point where the known distribution peaks.
#include <gtest/gtest.h>

#include <cmath>

#include "common/Error.hpp"
#include "render/ColourMap.hpp"
#include "render/DrawList.hpp"
#include "render/Render.hpp"
#include "tests/render/PixelChecks.hpp"

using namespace bedshear;
using namespace bedshear::render;
using namespace bedshear::render::test;

namespace {

constexpr double k_pi = 3.14159265358979323846;

Snapshot three_grains() {
  Snapshot s = empty_box({0.03, 0.015, 0.03});
  // Grains 0 and 1 in the default slab (y = 7.5 +- 2.5 mm), grain 2 well outside it.
  const Vec3 p[] = {{0.008, 0.0075, 0.01}, {0.022, 0.0075, 0.01}, {0.015, 0.002, 0.02}};
  for (int k = 0; k < 3; ++k) {
    s.grains.id.push_back(10 + k);
    s.grains.position.push_back(p[k]);
    s.grains.radius.push_back(0.0015);
    s.grains.species.push_back(0);
  }
  return s;
}

RenderOptions flat(View v) {
  return flat_options(v, 480, 480);
}

// 36 bins centred on -175, -165, ..., 175 deg (the analysis' bins), peaked at `peak`.
Rose peaked_rose(double peak) {
  Rose r{"bedload bottom", {0.15f, 0.4f, 0.9f}, {}, {}};
  for (int k = 0; k < 36; ++k) {
    const double a = -175 + 10.0 * k;
    double d = std::remainder(a - peak, 360.0);
    r.angle_deg.push_back(a);
    r.frequency.push_back(1 + 4 * std::exp(-(d / 20) * (d / 20)));
  }
  return r;
}

// Pixels from the rose's centre along `deg` (the paper's angle: 0 right, 90 up) still in colour.
double petal_length(const Image& img, const RoseCell& c, double deg, Pixel colour) {
  double len = 0;
  for (double rho = 2; rho < 1.2 * c.radius; rho += 0.25) {
    const double x = c.cx + rho * std::cos(deg * k_pi / 180);
    const double y = c.cy - rho * std::sin(deg * k_pi / 180);
    if (!near(img.at(static_cast<int>(x), static_cast<int>(y)), colour, 2)) break;
    len = rho;
  }
  return len;
}

}  // namespace

TEST(RenderFigures, MarkedGrainsTakeTheirGroupColourOverTheFadedSlab) {
  const Snapshot s = three_grains();
  const RenderOptions o = flat(View::Slab);
  const std::vector<MarkGroup> marks{{"creep", {0.1f, 0.7f, 0.2f}, {11, 12}}};
  const Image img = render_snapshot(s, o, marks);
  const Camera cam = view_camera(s, o, marks);
  // Grain 12 lies outside the slab and is drawn all the same, in the group colour.
  EXPECT_TRUE(near(pixel_at(img, cam, s.grains.position[1]), to8(marks[0].colour)));
  EXPECT_TRUE(near(pixel_at(img, cam, s.grains.position[2]), to8(marks[0].colour)));
  // The unmarked grain is its species colour faded towards the background by `fade`.
  EXPECT_TRUE(near(pixel_at(img, cam, s.grains.position[0]),
                   to8(mix(o.species_colours[0], o.background, o.fade))));
  // Without marks the slab view leaves out grain 12 and keeps the full species colour.
  const Image plain = render_snapshot(s, o);
  const Camera plain_cam = view_camera(s, o);
  EXPECT_TRUE(near(pixel_at(plain, plain_cam, s.grains.position[0]), to8(o.species_colours[0])));
  EXPECT_TRUE(near(pixel_at(plain, plain_cam, s.grains.position[2]), {255, 255, 255}));
}

TEST(RenderFigures, MarkedGrainsLieOverTheNetworksGrainsAndEnterTheLegend) {
  Snapshot s = three_grains();
  const RenderOptions o = flat(View::Network);
  const std::vector<MarkGroup> marks{{"bedload top", {0.9f, 0.8f, 0.1f}, {10}}};
  const Image img = render_snapshot(s, o, marks);
  EXPECT_TRUE(
      near(pixel_at(img, view_camera(s, o, marks), s.grains.position[0]), to8(marks[0].colour)));
  const DrawList dl = build_draw_list(s, o, marks);
  ASSERT_EQ(dl.legend.size(), 2U);  // the species, then the group
  EXPECT_EQ(dl.legend[1].name, "bedload top");
}

TEST(RenderFigures, UnknownMarkedIdIsAnInputErrorNamingIt) {
  const Snapshot s = three_grains();
  const std::vector<MarkGroup> marks{{"creep", {1, 0, 0}, {11, 4031}}};
  try {
    build_draw_list(s, flat(View::Slab), marks);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("4031"), std::string::npos) << e.what();
  }
}

TEST(RenderFigures, RosesLongestPetalLiesAtTheKnownContactAngle) {
  const Image picture(600, 400, {255, 255, 255});
  RenderOptions o = flat(View::Network);
  const std::vector<Rose> roses{peaked_rose(-45), peaked_rose(95)};
  const Image img = with_roses(picture, roses, o);
  const std::vector<RoseCell> cells = rose_cells(600, 400, roses.size());
  ASSERT_EQ(cells.size(), 2U);
  for (std::size_t k = 0; k < roses.size(); ++k) {
    const Pixel colour = to8(roses[k].colour);
    double best = -1, best_angle = 0;
    for (double a : roses[k].angle_deg) {
      const double len = petal_length(img, cells[k], a, colour);
      if (len > best) {
        best = len;
        best_angle = a;
      }
    }
    EXPECT_DOUBLE_EQ(best_angle, k == 0 ? -45.0 : 95.0);
    // Petal length = radius x frequency / largest frequency, to the stepping and a pixel.
    EXPECT_NEAR(best, cells[k].radius, 1.5);
    const double opposite = k == 0 ? 135.0 : -85.0;
    const double want = cells[k].radius * (1 + 4 * std::exp(-81.0)) / 5;
    EXPECT_NEAR(petal_length(img, cells[k], opposite, colour), want, 1.5);
  }
}

TEST(RenderFigures, RosesStripSitsAboveTheUnchangedPicture) {
  Image picture(300, 200, {255, 255, 255});
  picture.set(17, 123, {1, 2, 3});
  const std::vector<Rose> roses{peaked_rose(0)};
  const Image img = with_roses(picture, roses, flat(View::Network));
  const int strip = rose_strip_height(300, 200, 1);
  ASSERT_EQ(img.width, 300);
  ASSERT_EQ(img.height, 200 + strip);
  EXPECT_EQ(img.at(17, 123 + strip), (Pixel{1, 2, 3}));
}

TEST(RenderFigures, RoseWithoutContactsHasNoPetalsAndBadBinsAreRefused) {
  Rose empty = peaked_rose(0);
  std::fill(empty.frequency.begin(), empty.frequency.end(), 0.0);
  const Image img = with_roses(Image(300, 200, {255, 255, 255}), {empty}, flat(View::Network));
  const RoseCell c = rose_cells(300, 200, 1)[0];
  const double a = -150 * k_pi / 180;  // lower left: clear of the "no contacts" text
  EXPECT_EQ(img.at(static_cast<int>(c.cx + 0.5 * c.radius * std::cos(a)),
                   static_cast<int>(c.cy - 0.5 * c.radius * std::sin(a))),
            (Pixel{255, 255, 255}));
  Rose bad = peaked_rose(0);
  bad.frequency.pop_back();
  EXPECT_THROW(with_roses(Image(300, 200), {bad}, flat(View::Network)), InputError);
  Rose uneven = peaked_rose(0);
  uneven.angle_deg[3] += 2;
  EXPECT_THROW(with_roses(Image(300, 200), {uneven}, flat(View::Network)), InputError);
}
