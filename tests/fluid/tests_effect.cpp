// The `fluid` effect: what it builds, what it reports, bad input, and exact checkpoints.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>

#include "common/Error.hpp"
#include "fluid/FluidEffect.hpp"
#include "tests/io/MemoryState.hpp"

namespace bedshear {
namespace {

using test::MemoryState;
using test::Without;

System paper_system() {
  System sys;
  sys.domain.lid_schedule.t = {0};
  sys.domain.lid_schedule.u = {0.106};
  sys.clock.dt = 1e-6;
  sys.clock.coupling_interval = 100;
  return sys;
}

TEST(FluidEffect, BuildsThePaperGridAndConserves) {
  System sys = paper_system();
  EXPECT_FALSE(sys.fluid);
  FluidEffect e(Params::defaults(FluidEffect::schema()), sys);
  ASSERT_TRUE(sys.fluid);
  EXPECT_EQ(sys.fluid->grid.cells(), 10080u);
  EXPECT_EQ(sys.fluid->u.size(), 10080u);
  e.setup(sys);
  for (int n = 0; n < 3; ++n) e.advance_fluid(sys, sys.clock.fluid_dt());
  std::map<std::string, double> out;
  e.probe(sys, out);
  EXPECT_LT(out.at("fluid/max_mass_residual"), 1e-10);
  EXPECT_GT(out.at("fluid/sundials_steps"), 0);
  // The top cells move with the lid; the flow stays along x (round-off across it).
  const auto& g = sys.fluid->grid;
  EXPECT_GT(sys.fluid->u[g.index(0, 8, 14)].x, 0.01);
  EXPECT_NEAR(sys.fluid->u[g.index(0, 8, 14)].z, 0.0, 1e-15);
}

TEST(FluidEffect, HydrostaticPressureGradient) {
  System sys = paper_system();
  sys.gravity = {0, 0, -9.81};
  FluidEffect e(Params::defaults(FluidEffect::schema()), sys);
  e.setup(sys);
  e.advance_fluid(sys, 1e-4);
  EXPECT_NEAR(sys.fluid->grad_p[100].z, -931 * 9.81, 1e-9);
}

TEST(FluidEffect, RejectsBadCells) {
  System sys = paper_system();
  Params p = Params::defaults(FluidEffect::schema());
  p.set("cells", std::vector<double>{42, 16});
  EXPECT_THROW(FluidEffect(p, sys), InputError);
  p.set("cells", std::vector<double>{42, 16.5, 15});
  EXPECT_THROW(FluidEffect(p, sys), InputError);
}

TEST(FluidEffect, CheckpointContinuesBitForBit) {
  Params p = Params::defaults(FluidEffect::schema());
  p.set("cells", std::vector<double>{6, 8, 6});
  p.set("integrator", std::string("adaptive"));
  System a = paper_system(), b = paper_system();
  FluidEffect ea(p, a), eb(p, b);
  ea.setup(a);
  MemoryState mem;
  for (int n = 0; n < 6; ++n) {
    if (n == 3) ea.save(mem);
    a.clock.time = n * 1e-4;
    ea.advance_fluid(a, 1e-4);
  }
  eb.load(mem);
  eb.setup(b);
  for (int n = 3; n < 6; ++n) {
    b.clock.time = n * 1e-4;
    eb.advance_fluid(b, 1e-4);
  }
  for (std::size_t c = 0; c < a.fluid->u.size(); ++c) {
    ASSERT_EQ(a.fluid->u[c].x, b.fluid->u[c].x);
    ASSERT_EQ(a.fluid->dudt[c].x, b.fluid->dudt[c].x);
  }
}

// A checkpoint without the coefficients the projection's solver was factored at cannot continue
// with the same bits: refused, naming the dataset, rather than refactored silently.
TEST(FluidEffect, CheckpointWithoutTheProjectionReferenceIsRefused) {
  Params p = Params::defaults(FluidEffect::schema());
  p.set("cells", std::vector<double>{6, 8, 6});
  System a = paper_system(), b = paper_system();
  FluidEffect ea(p, a), eb(p, b);
  ea.setup(a);
  ea.advance_fluid(a, 1e-4);
  MemoryState mem;
  ea.save(mem);
  ASSERT_TRUE(mem.has("fluid/projection_reference"));
  try {
    eb.load(Without(mem, "fluid/projection_reference"));
    FAIL() << "loaded a checkpoint without fluid/projection_reference";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fluid/projection_reference"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace bedshear
