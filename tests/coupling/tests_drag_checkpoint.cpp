// The drag's state across a checkpoint: a checkpoint written before the drag kept its running
// mean of the grain velocities (no drag/vsum, drag/vseen, drag/vsum_count) restores with no
// evaluation counted, and the drag's probe then reads the same force as after restoring a
// current checkpoint (the return flow's coefficient is recomputed at the next fluid step in both),
// not 0/0.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/Drag.hpp"
#include "sim/MakeEffect.hpp"
#include "tests/coupling/MovingGrainsInLiquid.hpp"
#include "tests/io/MemoryState.hpp"

namespace bedshear {
namespace {

// A writer that drops the running mean, as checkpoints written before it existed.
class WithoutRunningMean final : public StateWriter {
 public:
  explicit WithoutRunningMean(StateWriter& to) : to_(to) {}
  void put(const std::string& n, const std::vector<double>& d) override {
    if (n != "drag/vsum" && n != "drag/vseen" && n != "drag/vsum_count") to_.put(n, d);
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
  for (const char* k : {"drag/force_x", "drag/force_y", "drag/force_z"}) {
    EXPECT_TRUE(std::isfinite(p_old.at(k))) << k;
    EXPECT_TRUE(std::isfinite(p_current.at(k))) << k;
    // Both restore the return flow's coefficient as zero until the next fluid step, so the
    // probe is K (u_f - v_p) summed in both: the same bits.
    EXPECT_EQ(p_old.at(k), p_current.at(k)) << k;
  }
  EXPECT_NE(p_old.at("drag/force_z"), 0.0);  // the grains move against the liquid: a real force

  // And the run goes on from it.
  for (int s = 0; s < 20; ++s) sim.step();
  for (const auto& [k, v] : probe(sim)) EXPECT_TRUE(std::isfinite(v)) << k;
}

}  // namespace
}  // namespace bedshear
