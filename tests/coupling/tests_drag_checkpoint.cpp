// The drag's state across a checkpoint: a checkpoint written before the drag kept its running
// mean of the grain velocities (no drag/vsum, drag/vseen, drag/vsum_count, nor the return flow's
// coefficients and drift that came later) restores with no evaluation counted, and the drag's
// probe then reads K (u_f - v_p) summed over the grains, finite, not 0/0; a current checkpoint
// restores the return flow's answer on the drift too.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/Drag.hpp"
#include "sim/MakeEffect.hpp"
#include "tests/Messages.hpp"
#include "tests/coupling/MovingGrainsInLiquid.hpp"
#include "tests/io/MemoryState.hpp"

namespace bedshear {
namespace {

// A writer that drops the running mean, as checkpoints written before it existed.
class WithoutRunningMean final : public StateWriter {
 public:
  explicit WithoutRunningMean(StateWriter& to) : to_(to) {}
  void put(const std::string& n, const std::vector<double>& d) override {
    for (const char* later : {"drag/vsum", "drag/vseen", "drag/vsum_count", "drag/drift_time",
                              "drag/return_drag_k", "drag/return_pressure_k"})
      if (n == later) return;
    to_.put(n, d);
  }
  void put(const std::string& n, const std::vector<std::int64_t>& d) override { to_.put(n, d); }

 private:
  StateWriter& to_;
};

Simulation sheared_grains() {
  return test::moving_grains_in_liquid([](System& sys) { return make_effect<Drag>(sys); }, 7, 3);
}

std::map<std::string, double> probe(const Simulation& sim) {
  std::map<std::string, double> out;
  sim.find("drag")->probe(sim.system(), out);
  return out;
}

TEST(DragCheckpoint, OldCheckpointWithoutRunningMeanProbesFinite) {
  Simulation sim = sheared_grains();
  sim.initialise();
  for (int s = 0; s < 15; ++s) sim.step();  // mid-interval: the running mean holds 5 evaluations
  Effect& drag = *sim.find("drag");
  test::MemoryState current, old;
  drag.save(current);
  WithoutRunningMean filter(old);
  drag.save(filter);
  ASSERT_FALSE(old.has("drag/vsum_count"));

  drag.load(current);
  const auto p_current = probe(sim);
  drag.load(old);
  const auto p_old = probe(sim);
  // K (u_f - v_p) from the saved arrays and the grains' velocities (none is held).
  const std::vector<double> K = current.get_real("drag/k");
  const std::vector<double> uf = current.get_real("drag/uf");
  const auto& vp = sim.system().grains.velocity;
  Vec3 F;
  for (std::size_t i = 0; i < K.size(); ++i)
    F += K[i] * (Vec3{uf[3 * i], uf[3 * i + 1], uf[3 * i + 2]} - vp[i]);
  const char* keys[] = {"drag/force_x", "drag/force_y", "drag/force_z"};
  for (int a = 0; a < 3; ++a) {
    EXPECT_TRUE(std::isfinite(p_old.at(keys[a]))) << keys[a];
    EXPECT_NEAR(p_old.at(keys[a]), F[a], 1e-14 * std::abs(F[a])) << keys[a];
    // The current checkpoint also restores the return flow's answer on the grains' drift.
    EXPECT_TRUE(std::isfinite(p_current.at(keys[a]))) << keys[a];
    EXPECT_NE(p_current.at(keys[a]), p_old.at(keys[a])) << keys[a];
  }
  EXPECT_NE(p_old.at("drag/force_z"), 0.0);  // the grains move against the liquid: a real force

  // And the run goes on from it.
  for (int s = 0; s < 20; ++s) sim.step();
  for (const auto& [k, v] : probe(sim)) EXPECT_TRUE(std::isfinite(v)) << k;
}

// A checkpoint from before the drag applied the return flow's pressure part kept that part's
// impulse as a total under pressure_gradient/, which cannot be split back into the grains'
// drifts: refused with the effect and the remedy named, before anything is restored.
TEST(DragCheckpoint, ReturnImpulseOfTheOlderFormIsRefused) {
  Simulation sim = sheared_grains();
  sim.initialise();
  for (int s = 0; s < 3; ++s) sim.step();
  Effect& drag = *sim.find("drag");
  test::MemoryState before, older, after;
  drag.save(before);
  WithoutRunningMean filter(older);
  drag.save(filter);
  older.put("pressure_gradient/return_impulse", std::vector<double>{0, 0, 1e-9});
  const std::string msg = test::message_of([&] { drag.load(older); });
  EXPECT_TRUE(test::has(msg, "drag")) << msg;
  EXPECT_TRUE(test::has(msg, "restart from a checkpoint written by this version")) << msg;
  drag.save(after);
  for (const char* k : {"drag/k", "drag/uf", "drag/ledger", "drag/vsum", "drag/drift_time"})
    EXPECT_EQ(after.get_real(k), before.get_real(k)) << k;
}

}  // namespace
}  // namespace bedshear
