// GrainSamples: the fluid's fields sampled at the grains in one pass must give, for any number of
// fields, the bits of GrainWeights::sample field by field, and must never serve a stale sample.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coupling/GrainSamples.hpp"
#include "coupling/VoidFractionKernelGaussian.hpp"
#include "tests/SameBits.hpp"
#include "tests/coupling/TestGrains.hpp"

namespace bedshear {
namespace {

std::vector<Vec3> random_field(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> f(n);
  for (auto& v : f) v = {u(rng), 1e-3 * u(rng), 1e5 * u(rng)};
  return f;
}

using test::same_bits;

struct WeightedGrains {
  Grid grid = Grid::box({0, 0, 0}, {0.012, 0.009, 0.015}, 8, 6, 10, 2.0);
  GrainSet grains = test::random_grains(grid, 80, 0.003);
  GrainWeights w;
  WeightedGrains() { VoidFractionKernelGaussian(0.5, 3.0).weights(grid, grains, w); }
};

TEST(GrainSamples, FusedPassGivesThePlainBitsForAnyNumberOfFields) {
  const WeightedGrains s;
  for (std::size_t n = 1; n <= 9; ++n) {
    std::vector<std::vector<Vec3>> fields;
    for (std::size_t k = 0; k < n; ++k)
      fields.push_back(random_field(s.grid.cells(), 11 + static_cast<unsigned>(k)));
    fields[0][3] = {-0.0, 0.0, -0.0};  // signed zeros keep their sign
    std::vector<const std::vector<Vec3>*> ptr;
    for (const auto& f : fields) ptr.push_back(&f);
    std::vector<std::vector<Vec3>> plain, fused;
    GrainSamples::sample_each(s.w, ptr, plain);
    GrainSamples::sample_fused(s.w, ptr, fused);
    ASSERT_EQ(fused.size(), n);
    for (std::size_t k = 0; k < n; ++k) EXPECT_TRUE(same_bits(plain[k], fused[k])) << n << " " << k;
  }
}

TEST(GrainSamples, ServesEachFieldAsSampledAloneAndNeverStale) {
  WeightedGrains s;
  FluidField f;
  f.grid = s.grid;
  f.allocate();
  f.u_exchange = random_field(s.grid.cells(), 1);
  f.grad_p = random_field(s.grid.cells(), 2);
  f.dudt = random_field(s.grid.cells(), 3);
  auto alone = [&](const std::vector<Vec3>& field) {
    std::vector<Vec3> out(s.w.grains());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = s.w.sample(i, field);
    return out;
  };
  GrainSamples samples;
  std::uint64_t version = 1;
  EXPECT_TRUE(same_bits(samples.at(s.w, version, f, &FluidField::u_exchange), alone(f.u_exchange)));
  EXPECT_TRUE(same_bits(samples.at(s.w, version, f, &FluidField::grad_p), alone(f.grad_p)));
  EXPECT_TRUE(same_bits(samples.at(s.w, version, f, &FluidField::dudt), alone(f.dudt)));
  // A field written since its sample (one component of one cell) is sampled again.
  f.grad_p[17].z += 1.0;
  EXPECT_TRUE(same_bits(samples.at(s.w, version, f, &FluidField::grad_p), alone(f.grad_p)));
  EXPECT_TRUE(same_bits(samples.at(s.w, version, f, &FluidField::u_exchange), alone(f.u_exchange)));
  // New weights (the grains moved): every field is sampled again with them.
  for (auto& p : s.grains.position) p.x += 1e-4;
  VoidFractionKernelGaussian(0.5, 3.0).weights(s.grid, s.grains, s.w);
  ++version;
  EXPECT_TRUE(same_bits(samples.at(s.w, version, f, &FluidField::dudt), alone(f.dudt)));
  EXPECT_TRUE(same_bits(samples.at(s.w, version, f, &FluidField::u_exchange), alone(f.u_exchange)));
  EXPECT_TRUE(same_bits(samples.at(s.w, version, f, &FluidField::grad_p), alone(f.grad_p)));
  // Another fluid (a new FluidField object) with the same weights: its own bytes are sampled.
  FluidField g = f;
  g.dudt = random_field(s.grid.cells(), 9);
  EXPECT_TRUE(same_bits(samples.at(s.w, version, g, &FluidField::dudt), alone(g.dudt)));
}

// The spread of one component (the pressure gradient's liquid_z): the bits of the spread of the
// vector with zeros in the other components, which leaves those as they were.
TEST(GrainWeights, SpreadComponentGivesTheVectorSpreadsBits) {
  WeightedGrains s;
  std::vector<double> inverse(s.grid.cells());
  for (int k = 0; k < s.grid.nz; ++k)
    for (int j = 0; j < s.grid.ny; ++j)
      for (int i = 0; i < s.grid.nx; ++i) inverse[s.grid.index(i, j, k)] = 1.0 / s.grid.volume(k);
  s.w.set_inverse_volumes(inverse);
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<Vec3> a = random_field(s.grid.cells(), 5), b = a;
    for (std::size_t i = 0; i < s.w.grains(); ++i) {
      const double q = 1e-3 * static_cast<double>(i) - 0.02;
      Vec3 v{};
      (&v.x)[axis] = q;
      s.w.spread(i, v, a);
      s.w.spread_component(i, q, b, axis);
    }
    EXPECT_TRUE(same_bits(a, b)) << "axis " << axis;
  }
}

}  // namespace
}  // namespace bedshear
