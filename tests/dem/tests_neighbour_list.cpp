// Neighbour list against brute force, and its rebuild criterion.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "dem/NeighbourList.hpp"
#include "tests/dem/RandomGrains.hpp"

namespace bedshear {
namespace {

GrainSet random_grains(const Domain& d, long long n) {
  return test::random_grains(d, n, 2.5e-3, 3e-4, 5e-4, 5);
}

TEST(NeighbourList, EqualsBruteForceWithPeriodicImages) {
  Domain d;
  d.lo = {0, 0, 0};
  d.hi = {0.02, 0.012, 0.03};
  d.periodic[0] = d.periodic[1] = true;
  const GrainSet g = random_grains(d, 200);
  const double skin = 4e-4;
  NeighbourList list(skin);
  list.build(g, d);
  const PeriodicImage image(d);
  std::set<std::pair<int, int>> expect, got;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (norm(image(g.position[i], g.position[j])) < g.radius[i] + g.radius[j] + skin)
        expect.insert({static_cast<int>(i), static_cast<int>(j)});
  const auto& rs = list.row_start();
  const auto& nb = list.nbr();
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_TRUE(std::is_sorted(nb.begin() + rs[i], nb.begin() + rs[i + 1]));
    for (int k = rs[i]; k < rs[i + 1]; ++k) got.insert({static_cast<int>(i), nb[k]});
  }
  EXPECT_GT(expect.size(), 100u);
  EXPECT_EQ(got.size(), list.pairs());  // no duplicates
  EXPECT_EQ(got, expect);
}

TEST(NeighbourList, RebuildOnlyAfterHalfTheSkinAndNotForAWrap) {
  Domain d;
  d.lo = {0, 0, 0};
  d.hi = {0.02, 0.02, 0.02};
  d.periodic[0] = true;
  d.periodic[1] = d.periodic[2] = false;
  GrainSet g = random_grains(d, 50);
  NeighbourList list(2e-4);
  list.build(g, d);
  EXPECT_FALSE(list.needs_rebuild(g, d));
  g.position[3].x += 0.02;  // the same point after a periodic wrap
  EXPECT_FALSE(list.needs_rebuild(g, d));
  g.position[3].y += 0.99e-4;
  EXPECT_FALSE(list.needs_rebuild(g, d));
  g.position[3].y += 0.02e-4;
  EXPECT_TRUE(list.needs_rebuild(g, d));
}

TEST(NeighbourList, ShortPeriodicBoxIsAnInputError) {
  Domain d;
  d.lo = {0, 0, 0};
  d.hi = {0.005, 0.02, 0.02};
  GrainSet g;
  g.add(0, {0.001, 0.01, 0.01}, 3e-3, 2500, 0);
  g.add(1, {0.004, 0.01, 0.014}, 3e-3, 2500, 0);
  NeighbourList list(2e-4);
  EXPECT_ANY_THROW(list.build(g, d));
}

}  // namespace
}  // namespace bedshear
