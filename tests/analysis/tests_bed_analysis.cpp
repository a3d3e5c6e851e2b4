// The whole analysis streamed over a synthetic run: a lattice bed in rigid shear.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/BedAnalysis.hpp"
#include "common/Error.hpp"
#include "tests/analysis/Lattice.hpp"

using namespace bedshear;
using namespace bedshear::analysis;

namespace {

const Scalar& scalar(const BedAnalysis& a, const std::string& name) {
  for (const Scalar& s : a.scalars)
    if (s.name == name) return s;
  throw std::runtime_error("no scalar " + name);
}

struct SyntheticRun {
  analysis::testing::LatticeSpec spec{4, 6, 1e-3, 5.0, 2, 20e-3};
  RunPhysics physics;
  SyntheticRun() {
    physics.fluid_density = 931;
    physics.viscosity = 0.651;
    physics.species_density = {2500, 2500};
    physics.lid = true;
    physics.lid_schedule.t = {0};
    physics.lid_schedule.u = {0.106};
    // A steady lid force of eta U / h over the 8 x 8 mm footprint, and a sample after the last
    // snapshot (t = 4.5 s) that the window leaves out.
    for (int k = 0; k <= 20; ++k) {
      physics.lid_force_time.push_back(0.25 * k);
      physics.lid_force_x.push_back(k < 20 ? -0.651 * 0.106 / 6e-3 * 64e-6 : -1.0);
    }
  }
  bool mixed = false;  // half the grains of every layer large, with 3x the small ones' F_c,z
  BedAnalysis analyse(std::size_t count, AnalysisOptions o = {}) const {
    std::size_t reads = 0, reported = 0;
    BedAnalysis a = analyze_bed(
        count,
        [&](std::size_t k) {
          ++reads;
          Snapshot s = analysis::testing::lattice(spec);
          s.time = 0.5 * static_cast<double>(k);
          for (std::size_t i = 0; mixed && i < s.grains.id.size(); ++i) {
            s.grains.species[i] = static_cast<int>(i % 2);
            s.grains.force_contact.push_back({0, 0, i % 2 == 0 ? 3e-5 : 1e-5});
          }
          return s;
        },
        physics, o, [&](std::size_t done, std::size_t) { reported = done; });
    EXPECT_EQ(reads, count);  // each snapshot read once: streamed
    EXPECT_EQ(reported, count);
    return a;
  }
};

}  // namespace

TEST(BedAnalysis, LatticeInRigidShearGivesItsProfilesWithoutError) {
  const SyntheticRun run;
  const BedAnalysis a = run.analyse(10);
  const double d = 2e-3, w = d / 4;
  EXPECT_NEAR(a.constants.diameter, d, 1e-15);
  EXPECT_NEAR(a.bins.width, w, 1e-18);
  EXPECT_EQ(a.bins.count, 40);  // 20 mm
  EXPECT_EQ(a.large, 0);        // same diameters: the first species of the largest
  const GroupResult& all = a.groups[0];
  for (int k = 0; k < 24; ++k) {  // the 6 layers: V_x of each bin is its layer's, no error
    const auto kk = static_cast<std::size_t>(k);
    const double layer_z = (std::floor(k / 4.0) + 0.5) * d;
    EXPECT_NEAR(all.profiles[kVx].mean[kk], run.spec.rate * layer_z, 1e-15) << k;
    EXPECT_NEAR(all.profiles[kVx].error[kk], 0.0, 1e-16);  // round-off of identical samples
  }
  // phi_sat is a whole layer's pi/6; z_s where the top layer's outer slab crosses half of it.
  const double phi_out = std::numbers::pi * 5 / 48;  // n^2 (5/24) pi r^3 / (A w)
  EXPECT_NEAR(scalar(a, "phi_sat").value, std::numbers::pi / 6, 1e-13);
  const double zs = 12e-3 - w / 2 + w * (phi_out - std::numbers::pi / 12) / phi_out;
  EXPECT_NEAR(scalar(a, "z_s").value, zs, 1e-15);
  EXPECT_NEAR(scalar(a, "z_s").error, 0.0, 1e-17);
  // theta from the lid alone, h_f = H - z_s, d = 2 mm.
  const double theta_lid = 0.651 * 0.106 / (20e-3 - zs) / ((2500 - 931) * 9.81 * d);
  EXPECT_NEAR(scalar(a, "theta_lid").value, theta_lid, 1e-12);
  // The lid's measured stress: -F_x / A over the snapshots' span (4.5 s) only.
  const double tau = 0.651 * 0.106 / 6e-3;
  EXPECT_NEAR(scalar(a, "lid_shear_stress").value, tau, 1e-12);
  EXPECT_NEAR(scalar(a, "lid_shear_stress").error, 0, 1e-12);
  EXPECT_NEAR(scalar(a, "theta_stress").value, tau / ((2500 - 931) * 9.81 * d), 1e-12);
  // C_l: the bottom two layers are large.
  EXPECT_EQ(a.concentration_start[0], 1.0);
  EXPECT_EQ(a.concentration_start[8], 0.0);
  EXPECT_EQ(a.concentration_tail.mean[7], 1.0);
  EXPECT_EQ(a.concentration_map.size(), 10u * 40u);
  // Nothing segregates: alpha stays 0 and there is no rise to fit.
  for (double x : a.alpha) EXPECT_EQ(x, 0.0);
  EXPECT_FALSE(a.alpha_fit.ok);
  EXPECT_EQ(a.track_ids.size(), 32u);
  EXPECT_EQ(a.track_z.size(), 10u * 32u);
}

TEST(BedAnalysis, CoordinationOnBinsOfOneLayerIsFiveAtTheEndsAndSixInside) {
  const SyntheticRun run;
  AnalysisOptions o;
  o.bin_width = 1;  // bins of one d: each holds one layer's centres
  const BedAnalysis a = run.analyse(4, o);
  const std::vector<double> expect{5, 6, 6, 6, 6, 5};
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(a.groups[0].profiles[kCoordination].mean[k], expect[k]) << k;
    EXPECT_EQ(a.groups[0].profiles[kCoordination].error[k], 0.0);
    EXPECT_NEAR(a.groups[0].profiles[kPhi].mean[k], std::numbers::pi / 6, 1e-14);
  }
  // Per species: the large grains are the bottom two layers.
  EXPECT_EQ(a.groups[1].profiles[kCoordination].mean[0], 5);
  EXPECT_TRUE(std::isnan(a.groups[1].profiles[kCoordination].mean[2]));
  EXPECT_EQ(a.groups[2].profiles[kCoordination].mean[5], 5);
}

TEST(BedAnalysis, LargeGrainsContactForceOverAllGrainsAtEachHeight) {
  // Half the grains of each layer are large and carry 3e-5 N upward, the rest 1e-5 N: the mean
  // of a layer is 2e-5 N, and F_cl,z / F_c,z = 1.5 in every bin at every time.
  SyntheticRun run;
  run.mixed = true;
  AnalysisOptions o;
  o.bin_width = 1;
  const BedAnalysis a = run.analyse(3, o);
  ASSERT_EQ(a.contact_z_ratio_map.size(), 3u * 10u);
  for (std::size_t t = 0; t < 3; ++t)
    for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(a.contact_z_ratio_map[t * 10 + k], 1.5, 1e-14);
  EXPECT_TRUE(std::isnan(a.contact_z_ratio_map[7]));  // above the bed: no grains
}

TEST(BedAnalysis, ALargeSpeciesThatIsNotThereIsNamed) {
  const SyntheticRun run;
  AnalysisOptions o;
  o.large_species = "boulders";
  try {
    run.analyse(2, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("choose one of: large, small"), std::string::npos);
  }
}
