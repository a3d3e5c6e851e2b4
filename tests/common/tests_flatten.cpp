// Vec3 arrays to flat doubles and back (checkpoints): row by row, exact, and the inverse.
#include <gtest/gtest.h>

#include <vector>

#include "common/Flatten.hpp"

using namespace bedshear;

TEST(Flatten, RowByRowAndBackExactly) {
  const std::vector<Vec3> v{{1, 2, 3}, {-0.1, 1e-300, 4.5e12}};
  const std::vector<double> f = flatten(v);
  EXPECT_EQ(f, (std::vector<double>{1, 2, 3, -0.1, 1e-300, 4.5e12}));
  EXPECT_EQ(unflatten(f), v);
  EXPECT_TRUE(unflatten({}).empty());
}
