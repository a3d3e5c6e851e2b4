// x-y profiles of one snapshot on configurations whose profiles are known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/SpaceProfiles.hpp"
#include "tests/analysis/Lattice.hpp"

using namespace bedshear;
using namespace bedshear::analysis;
using analysis::testing::lattice;
using analysis::testing::LatticeSpec;

TEST(SpaceProfiles, SimpleCubicLatticeHasPhiPiOverSixAndCoordinationSixInside) {
  const LatticeSpec spec{};
  const Snapshot s = lattice(spec);
  const double a = 2 * spec.radius;
  const ZBins bins{0, a, spec.layers};  // one bin per layer: each holds its layer exactly
  const SpaceProfiles p = space_profiles(s, contact_ends(s), bins, 0);
  for (int k = 0; k < spec.layers; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    EXPECT_NEAR(p.groups[0][kPhi][kk], std::numbers::pi / 6, 1e-14) << k;
    const double z = (k + 0.5) * a;
    EXPECT_NEAR(p.groups[0][kVx][kk], spec.rate * z, 1e-15) << k;
    const double inside = k == 0 || k == spec.layers - 1 ? 5 : 6;
    EXPECT_DOUBLE_EQ(p.groups[0][kCoordination][kk], inside) << k;
  }
}

TEST(SpaceProfiles, FineBinsFollowTheSpheresCrossSection) {
  // Bins of a/4: in each, n^2 spheres contribute their slab, pi (r^2 - z^2) integrated.
  const LatticeSpec spec{};
  const Snapshot s = lattice(spec);
  const double a = 2 * spec.radius, r = spec.radius, w = a / 4;
  const ZBins bins{0, w, 4 * spec.layers};
  const SpaceProfiles p = space_profiles(s, contact_ends(s), bins, -1);
  const double area = s.box_hi.x * s.box_hi.y;
  auto slab = [&](double u0, double u1) {  // integral of pi (r^2 - u^2) du, u from the centre
    return std::numbers::pi * (r * r * (u1 - u0) - (u1 * u1 * u1 - u0 * u0 * u0) / 3);
  };
  const double outer = spec.n * spec.n * slab(-r, -r / 2) / (area * w);
  const double inner = spec.n * spec.n * slab(-r / 2, 0) / (area * w);
  for (int k = 0; k < bins.count; ++k) {
    const double expect = (k % 4 == 0 || k % 4 == 3) ? outer : inner;
    EXPECT_NEAR(p.groups[0][kPhi][static_cast<std::size_t>(k)], expect, 1e-13) << k;
  }
  EXPECT_TRUE(p.concentration.empty());
}

TEST(SpaceProfiles, TwoSpeciesInKnownLayersGiveTheirConcentration) {
  LatticeSpec spec;
  spec.large_layers = 2;
  const Snapshot s = lattice(spec);
  const double a = 2 * spec.radius;
  const SpaceProfiles p = space_profiles(s, contact_ends(s), ZBins{0, a / 2, 2 * spec.layers}, 0);
  for (std::size_t k = 0; k < p.concentration.size(); ++k)
    EXPECT_EQ(p.concentration[k], k < 4 ? 1.0 : 0.0) << k;
  // Per species: the large group holds the bottom layers only.
  EXPECT_NEAR(p.groups[1][kPhi][0], p.groups[0][kPhi][0], 1e-15);
  EXPECT_EQ(p.groups[1][kPhi][5], 0.0);
  EXPECT_TRUE(std::isnan(p.groups[1][kVx][5]));
}

TEST(SpaceProfiles, MeanForcesAndTheContactShearStressAcrossEachPlane) {
  const LatticeSpec spec{4, 3, 1e-3, 0.0, 0, 0};
  Snapshot s = lattice(spec);
  const double a = 2 * spec.radius;
  for (std::size_t i = 0; i < s.grains.id.size(); ++i) {
    s.grains.force_fluid.push_back({0.5e-4 * s.grains.position[i].z / a, 0, 2e-5});
    s.grains.force_contact.push_back({-1e-5, 0, 3e-5});
  }
  // Each vertical contact: the upper grain pushes the lower one by f in +x.
  const double f = 2e-4;
  for (std::size_t m = 0; m < s.contacts.i.size(); ++m)
    if (s.contacts.point[m].z != s.grains.position[static_cast<std::size_t>(s.contacts.i[m])].z)
      s.contacts.force_tangential[m] = {f, 0, 0};  // on grain i, the lower one
  const SpaceProfiles p = space_profiles(s, contact_ends(s), ZBins{0, a / 2, 6}, -1);
  const double area = s.box_hi.x * s.box_hi.y;
  for (std::size_t k = 0; k < 6; ++k) {
    // Bin centres at a/4, 3a/4, ...: the planes between layers are crossed by n^2 contacts.
    const double zc = (static_cast<double>(k) + 0.5) * a / 2;
    const bool between = (zc > 0.5 * a && zc < 1.5 * a) || (zc > 1.5 * a && zc < 2.5 * a);
    EXPECT_NEAR(p.shear_stress[k], between ? 16 * f / area : 0.0, 1e-12) << k;
  }
  // Forces on bins of one layer each (centres in the middle of the bins).
  const SpaceProfiles q = space_profiles(s, contact_ends(s), ZBins{0, a, 3}, -1);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(q.groups[0][kFluidX][k], 0.5e-4 * (static_cast<double>(k) + 0.5), 1e-18) << k;
    EXPECT_DOUBLE_EQ(q.groups[0][kFluidZ][k], 2e-5);
    EXPECT_NEAR(q.groups[0][kContact][k], std::hypot(1e-5, 3e-5), 1e-18);
  }
}
