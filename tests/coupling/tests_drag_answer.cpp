// The drag's DEM-step kernel against its plain form: the same bits on every grain.
#include <random>

#include <gtest/gtest.h>

#include "coupling/DragAnswer.hpp"
#include "tests/SameBits.hpp"
#include "tests/coupling/TestGrains.hpp"

namespace bedshear {
namespace {

// The plain form the kernel is speed work on: each update applied to the arrays as written.
void plain_answer(GrainSet& g, ReturnFlow& rf, const std::vector<double>& k,
                  const std::vector<Vec3>& uf, std::vector<Vec3>& ledger, double h, bool pressure) {
  const double mean = 1.0 / static_cast<double>(rf.count + 1);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const Vec3 v = g.motion_velocity(i);
    const Vec3 drift = mean * (rf.vsum[i] + v) - rf.vseen[i];
    const Vec3 F = k[i] * (uf[i] - v) - rf.drag_k[i] * drift;
    g.force[i] += F;
    if (g.fixed[i] == GrainSet::kFree) ledger[i] += h * F;
    rf.vsum[i] += v;
    if (pressure) {
      g.force[i] -= rf.pressure_k[i] * drift;
      rf.drift_time[i] += h * drift;
    }
  }
}

using test::same_bits;

TEST(DragAnswer, HasThePlainBits) {
  const Grid grid = Grid::box({0, 0, 0}, {0.02, 0.01, 0.02}, 4, 2, 4);
  for (const bool pressure : {false, true}) {
    GrainSet g = test::random_grains(grid, 1000, 1e-3);
    const std::size_t n = g.size();
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    for (std::size_t i = 0; i < n; ++i)  // free, held and prescribed grains mixed
      g.fixed[i] = i % 7 == 3 ? GrainSet::kHeld : (i % 11 == 5 ? GrainSet::kPrescribed : 0);
    test::random_vectors(g.velocity, {0.1, 0.05, 0.2}, 5);
    test::random_vectors(g.force, {1e-3, 1e-3, 1e-2}, 6);
    ReturnFlow rf;
    rf.count = 13;
    rf.vseen.resize(n);
    rf.vsum.resize(n);
    rf.drift_time.resize(n);
    test::random_vectors(rf.vseen, {0.1, 0.1, 0.1}, 8);
    test::random_vectors(rf.vsum, {1.0, 1.0, 1.0}, 9);
    test::random_vectors(rf.drift_time, {1e-6, 1e-6, 1e-6}, 10);
    std::vector<double> k(n);
    rf.drag_k.resize(n);
    rf.pressure_k.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      k[i] = 1e-3 * u(rng);
      rf.drag_k[i] = 1e-2 * u(rng);
      rf.pressure_k[i] = 1e-2 * u(rng);
    }
    std::vector<Vec3> uf(n), ledger(n);
    test::random_vectors(uf, {0.3, 0.1, 0.1}, 11);
    test::random_vectors(ledger, {1e-6, 1e-6, 1e-6}, 12);
    GrainSet g2 = g;
    ReturnFlow rf2 = rf;
    std::vector<Vec3> ledger2 = ledger;
    for (int step = 0; step < 3; ++step) {  // three steps: the running sums feed back
      const double h = step == 0 ? 0.5e-6 : 1e-6;
      drag_answer(g, rf, k, uf, ledger, h, pressure);
      plain_answer(g2, rf2, k, uf, ledger2, h, pressure);
      ++rf.count;
      ++rf2.count;
    }
    EXPECT_TRUE(same_bits(g.force, g2.force)) << "pressure " << pressure;
    EXPECT_TRUE(same_bits(ledger, ledger2)) << "pressure " << pressure;
    EXPECT_TRUE(same_bits(rf.vsum, rf2.vsum)) << "pressure " << pressure;
    EXPECT_TRUE(same_bits(rf.drift_time, rf2.drift_time)) << "pressure " << pressure;
  }
}

}  // namespace
}  // namespace bedshear
