// DefaultInit: a vector with it behaves as a std::vector in every use the weights make of it
// (values kept across resizes, copies, inserts, construction with a value), only without zeroing.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "common/DefaultInit.hpp"

namespace bedshear {
namespace {

using Doubles = std::vector<double, DefaultInit<double>>;

TEST(DefaultInit, BehavesAsAVectorWhereValuesAreWritten) {
  Doubles a;
  for (int i = 0; i < 100; ++i) a.push_back(0.5 * i);
  a.resize(1000);  // the new elements are written before they are read
  for (std::size_t i = 100; i < a.size(); ++i) a[i] = -static_cast<double>(i);
  a.resize(50);
  ASSERT_EQ(a.size(), 50u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], 0.5 * static_cast<double>(i));
  Doubles b(a);
  b.insert(b.end(), a.begin() + 10, a.begin() + 20);
  ASSERT_EQ(b.size(), 60u);
  EXPECT_EQ(b[55], a[15]);
  const Doubles c(7, 3.25);  // construction with a value still sets it
  for (double v : c) EXPECT_EQ(v, 3.25);
  std::vector<std::uint32_t, DefaultInit<std::uint32_t>> d{1, 2, 3};
  d.emplace_back(4u);
  EXPECT_EQ(d.back(), 4u);
  EXPECT_EQ(d.size(), 4u);
}

}  // namespace
}  // namespace bedshear
