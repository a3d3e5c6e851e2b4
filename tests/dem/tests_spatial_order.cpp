// The grains' spatial order (SpatialOrder), the permutation of a GrainSet, and the neighbour list
// carried into a new order (NeighbourList::permute) against a fresh build.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "dem/NeighbourList.hpp"
#include "dem/SpatialOrder.hpp"
#include "tests/Shuffled.hpp"
#include "tests/dem/RandomGrains.hpp"

namespace bedshear {
namespace {

Domain box() {
  Domain d;
  d.lo = {0, 0, 0};
  d.hi = {0.06, 0.03, 0.03};
  d.periodic[0] = true;
  return d;
}

GrainSet random_grains(const Domain& d, long long n) {
  return test::random_grains(d, n, 2e-3, 1e-4, 2e-4, 3);
}

using test::shuffled;

TEST(SpatialOrder, MortonIndexInterleavesTheBits) {
  EXPECT_EQ(morton_index(1, 0, 0), 1u);
  EXPECT_EQ(morton_index(0, 1, 0), 2u);
  EXPECT_EQ(morton_index(0, 0, 1), 4u);
  // x = 011, y = 101, z = 110: bit b of x, y, z at 3b, 3b + 1, 3b + 2.
  EXPECT_EQ(morton_index(3, 5, 6), (1u + 2u) + (8u + 32u) + (128u + 256u));
  const std::uint32_t top = (1u << 21) - 1;
  EXPECT_EQ(morton_index(top, top, top), (std::uint64_t{1} << 63) - 1);
}

TEST(SpatialOrder, IsAFunctionOfPositionsAndIdsAlone) {
  const Domain d = box();
  GrainSet a = random_grains(d, 3000);
  GrainSet b = a;
  b.permute(shuffled(b.size(), 11));
  ASSERT_NE(a.id, b.id);
  a.permute(spatial_order(a, d, 4.2e-3));
  b.permute(spatial_order(b, d, 4.2e-3));
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.position, b.position);
  // Sorted already: nothing to do.
  EXPECT_TRUE(spatial_order(a, d, 4.2e-3).empty());
}

TEST(SpatialOrder, NonFiniteAndFarOutPositionsGoToTheEdgeCells) {
  // A grain gone NaN (the run stops on it after the step) or flung far outside the box: its cell
  // is clamped before the conversion to an integer, which has no defined value otherwise (the
  // sanitized build checks float-cast-overflow). NaN takes the first cell along each axis, far
  // out the edge cell on its side: the order is the one of grains placed in those cells.
  const Domain d = box();
  GrainSet wild = random_grains(d, 50);
  wild.position[10] = {std::nan(""), std::nan(""), std::nan("")};
  wild.position[20] = {1e300, -1e300, 1e300};
  GrainSet tame = wild;
  tame.position[10] = d.lo;
  tame.position[20] = {d.hi.x - 1e-9, d.lo.y, d.hi.z - 1e-9};
  const Permutation p = spatial_order(wild, d, 4.2e-3);
  ASSERT_EQ(p.size(), wild.size());
  EXPECT_EQ(p.from, spatial_order(tame, d, 4.2e-3).from);
}

// Median distance in storage between the two grains of a neighbour pair.
double median_pair_distance(const GrainSet& g, const Domain& d) {
  NeighbourList list(2e-4);
  list.build(g, d);
  std::vector<int> gap;
  for (std::size_t i = 0; i + 1 < list.row_start().size(); ++i)
    for (int k = list.row_start()[i]; k < list.row_start()[i + 1]; ++k)
      gap.push_back(static_cast<int>(i) - list.nbr()[k]);
  std::nth_element(gap.begin(), gap.begin() + gap.size() / 2, gap.end());
  return gap[gap.size() / 2];
}

TEST(SpatialOrder, PutsNeighboursNearInMemory) {
  // In a random order a pair's grains are as far apart in storage as two random rows: the
  // median of |U1 - U2| for uniform U is 1 - 1/sqrt 2, 0.29 n. Sorted, they share a cell or a
  // neighbouring one, near in the Morton order: at least ten times nearer.
  const Domain d = box();
  GrainSet g = random_grains(d, 4000);
  g.permute(shuffled(g.size(), 21));
  const double n = static_cast<double>(g.size());
  const double before = median_pair_distance(g, d);
  EXPECT_NEAR(before / n, 1 - 1 / std::sqrt(2.0), 0.03);
  g.permute(spatial_order(g, d, 4.2e-3));
  EXPECT_LT(median_pair_distance(g, d), 0.029 * n);
}

TEST(SpatialOrder, GrainSetPermuteMovesEveryArrayAlike) {
  const Domain d = box();
  const GrainSet a = random_grains(d, 500);
  GrainSet b = a;
  b.velocity_estimate = b.velocity;
  b.omega_estimate = b.omega;
  for (std::size_t i = 0; i < b.size(); ++i) {
    b.force[i] = {static_cast<double>(i), 0, 0};
    b.added_mass[i] = 1e-9 * static_cast<double>(i);
    b.fixed[i] = static_cast<std::uint8_t>(i % 3);
    b.species[i] = static_cast<int>(i % 2);
  }
  const Permutation p = shuffled(a.size(), 5);
  GrainSet c = b;
  c.permute(p);
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto o = static_cast<std::size_t>(p.from[k]);
    ASSERT_EQ(p.to[o], static_cast<std::int32_t>(k));
    EXPECT_EQ(c.id[k], b.id[o]);
    EXPECT_EQ(c.position[k], b.position[o]);
    EXPECT_EQ(c.velocity_estimate[k], b.velocity_estimate[o]);
    EXPECT_EQ(c.force[k], b.force[o]);
    EXPECT_EQ(c.radius[k], b.radius[o]);
    EXPECT_EQ(c.mass[k], b.mass[o]);
    EXPECT_EQ(c.inertia[k], b.inertia[o]);
    EXPECT_EQ(c.added_mass[k], b.added_mass[o]);
    EXPECT_EQ(c.fixed[k], b.fixed[o]);
    EXPECT_EQ(c.species[k], b.species[o]);
  }
}

TEST(SpatialOrder, PermutedNeighbourListEqualsAFreshBuild) {
  const Domain d = box();
  const GrainSet g = random_grains(d, 2000);
  NeighbourList list(3e-4);
  list.build(g, d);
  const auto old_rs = list.row_start();
  const auto old_nb = list.nbr();
  std::vector<std::int32_t> old_row(old_nb.size());
  for (std::size_t i = 0; i + 1 < old_rs.size(); ++i)
    for (int k = old_rs[i]; k < old_rs[i + 1]; ++k) old_row[k] = static_cast<std::int32_t>(i);

  const Permutation p = spatial_order(g, d, 4.2e-3);
  ASSERT_FALSE(p.empty());
  std::vector<std::int32_t> from, flipped;
  list.permute(p, from, flipped);
  GrainSet h = g;
  h.permute(p);
  NeighbourList fresh(3e-4);
  fresh.build(h, d);
  EXPECT_EQ(list.row_start(), fresh.row_start());
  EXPECT_EQ(list.nbr(), fresh.nbr());
  EXPECT_EQ(list.built_positions(), fresh.built_positions());
  // Each new slot is its old pair, seen from the other grain when flipped.
  int flips = 0;
  for (std::size_t i = 0; i + 1 < list.row_start().size(); ++i)
    for (int k = list.row_start()[i]; k < list.row_start()[i + 1]; ++k) {
      const std::int32_t o = from[k];
      const std::int32_t a = p.from[i], b = p.from[list.nbr()[k]];
      flips += flipped[k];
      if (flipped[k])
        EXPECT_TRUE(old_row[o] == b && old_nb[o] == a);
      else
        EXPECT_TRUE(old_row[o] == a && old_nb[o] == b);
    }
  EXPECT_GT(flips, 0);
  EXPECT_EQ(std::set<std::int32_t>(from.begin(), from.end()).size(), from.size());
}

}  // namespace
}  // namespace bedshear
