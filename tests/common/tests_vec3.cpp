// Vec3 algebra against hand-computed values.
#include <gtest/gtest.h>

#include "common/Vec3.hpp"

using namespace bedshear;

TEST(Vec3, AlgebraByHand) {
  const Vec3 a{1, 2, 3}, b{4, -5, 6};
  EXPECT_EQ(a + b, (Vec3{5, -3, 9}));
  EXPECT_EQ(a - b, (Vec3{-3, 7, -3}));
  EXPECT_EQ(2.0 * a, (Vec3{2, 4, 6}));
  EXPECT_EQ(dot(a, b), 12.0);                  // 4 - 10 + 18
  EXPECT_EQ(cross(a, b), (Vec3{27, 6, -13}));  // (2*6+15, 12-6, -5-8)
  EXPECT_EQ(dot(cross(a, b), a), 0.0);
  EXPECT_EQ(norm(Vec3{3, 4, 12}), 13.0);
  Vec3 c = a;
  c[2] = 7;
  EXPECT_EQ(c.z, 7.0);
}
