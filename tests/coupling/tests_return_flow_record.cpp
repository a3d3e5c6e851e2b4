// The return flow's pressure part is applied in the drag's pass over the grains (they share the
// running mean, ReturnFlow), but the force record gives it to the pressure-gradient force: its
// recorded force is exactly minus that part (the mock liquid has no pressure gradient, so the
// held -V_p grad p is zero), and it pushes sinking grains up.
#include <gtest/gtest.h>

#include <stdexcept>

#include "coupling/CouplingState.hpp"
#include "tests/coupling/ReturnFlowScene.hpp"

namespace bedshear {
namespace {

// Grains dragged down by the mock liquid, which no pressure holds: they drift down.
Simulation sinking_grains(bool pressure_gradient) {
  return test::grains_in_return_flow(false, "implicit", pressure_gradient);
}

const std::vector<Vec3>& recorded(const Simulation& sim, const std::string& name) {
  for (const auto& r : sim.grain_forces())
    if (r.what.name == name) return r.force;
  throw std::runtime_error("no recorded " + name);
}

TEST(ReturnFlowRecord, ThePressurePartIsRecordedAsThePressureGradients) {
  Simulation sim = sinking_grains(true);
  sim.run(1.0, 7, {});  // 7 fluid steps; the last DEM step is recorded
  const ReturnFlow& rf = *sim.system().coupling->return_flow;
  ASSERT_TRUE(rf.answered);
  const std::vector<Vec3>& pressure = recorded(sim, "force_pressure");
  ASSERT_EQ(pressure.size(), sim.system().grains.size());
  int up = 0;
  for (std::size_t i = 0; i < pressure.size(); ++i) {
    const Vec3 part = -1.0 * rf.pressure_force(i);
    EXPECT_EQ(pressure[i].x, part.x) << i;
    EXPECT_EQ(pressure[i].y, part.y) << i;
    EXPECT_EQ(pressure[i].z, part.z) << i;
    up += pressure[i].z > 0;
  }
  // The grains sink faster in each interval: the answer to their drift pushes them up.
  EXPECT_GT(up, 100);
}

TEST(ReturnFlowRecord, WithoutAPressureGradientTheDragAppliesNoPressurePart) {
  Simulation sim = sinking_grains(false);
  sim.run(1.0, 7, {});
  const ReturnFlow& rf = *sim.system().coupling->return_flow;
  EXPECT_FALSE(rf.answered);
  EXPECT_TRUE(rf.liquid_z.empty());
  EXPECT_EQ(rf.impulse.z, 0.0);
}

}  // namespace
}  // namespace bedshear
