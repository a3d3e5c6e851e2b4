// Contacts at known angles around a grain, in the paper's convention.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/ContactAngles.hpp"

using namespace bedshear;
using namespace bedshear::analysis;

TEST(ContactAngles, ConventionZeroDownstreamNinetyUp) {
  const Vec3 c{0.01, 0.005, 0.01};
  const double r = 1e-3, s = r / std::sqrt(2.0);
  EXPECT_NEAR(contact_angle_xz(c, c + Vec3{r, 0, 0}, 0), 0, 1e-12);
  EXPECT_NEAR(contact_angle_xz(c, c + Vec3{0, 0, r}, 0), 90, 1e-12);
  EXPECT_NEAR(contact_angle_xz(c, c + Vec3{s, 0.3e-3, -s}, 0), -45, 1e-12);  // y is projected out
  EXPECT_NEAR(contact_angle_xz(c, c + Vec3{-r, 0, 0}, 0), 180, 1e-12);
  // Across the periodic boundary: a point at x = 0.1 mm seen from x = 29.9 mm of a 30 mm box is
  // 0.2 mm downstream.
  EXPECT_NEAR(contact_angle_xz({29.9e-3, 0, 0.01}, {0.1e-3, 0, 0.01 - 0.2e-3}, 30e-3), -45, 1e-9);
}

TEST(ContactAngles, HistogramCountsEachContactOfTheSpeciesInItsLayer) {
  Snapshot s;
  s.species_names = {"large", "small"};
  s.box_lo = {0, 0, 0};
  s.box_hi = {0.03, 0.01, 0.03};
  auto grain = [&](std::int64_t id, Vec3 x, int sp) {
    s.grains.id.push_back(id);
    s.grains.position.push_back(x);
    s.grains.velocity.push_back({});
    s.grains.omega.push_back({});
    s.grains.radius.push_back(1.5e-3);
    s.grains.species.push_back(sp);
  };
  const double q = 1.25e-3 / std::sqrt(2.0);
  grain(0, {0.01, 0.005, 0.005}, 0);                  // large, low layer
  grain(1, {0.01 + 2 * q, 0.005, 0.005 - 2 * q}, 1);  // small, at -45 deg from grain 0
  grain(2, {0.01, 0.005, 0.0075}, 1);                 // small, straight above grain 0
  grain(3, {0.02, 0.005, 0.02}, 0);                   // large, high layer, only a wall contact
  auto contact = [&](std::int64_t i, std::int64_t j, Vec3 p) {
    s.contacts.i.push_back(i);
    s.contacts.j.push_back(j);
    s.contacts.point.push_back(p);
    s.contacts.force_normal.push_back({});
    s.contacts.force_tangential.push_back({});
  };
  contact(0, 1, {0.01 + q, 0.005, 0.005 - q});
  contact(2, 0, {0.01, 0.005, 0.00625});
  contact(3, -1, {0.02, 0.005, 0.0185});  // a wall: not counted
  ContactAngles h(ZBins{0, 0.01, 3}, 6, 0, 0.03);
  h.add(s, contact_ends(s));
  const auto low = h.layer(0, 0.01), high = h.layer(0.01, 0.03);
  // 6 bins of 60 deg from -180: -45 deg in bin 2 ([-60, 0)), 90 deg in bin 4 ([60, 120)).
  std::vector<double> expect(6, 0.0);
  expect[2] = 1;
  expect[4] = 1;
  EXPECT_EQ(low, expect);
  EXPECT_EQ(high, std::vector<double>(6, 0.0));
  EXPECT_DOUBLE_EQ(h.angle_centre(2), -30);
}
