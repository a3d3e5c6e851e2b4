// The virtual mass across a checkpoint: a checkpoint of the older format (a per-grain ledger of
// the held force's time instead of virtual_mass/held_time) is refused with an error that names
// the effect and the remedy, and leaves the effect's state as it was; the current format
// restores and the run goes on.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/VirtualMass.hpp"
#include "sim/MakeEffect.hpp"
#include "tests/Messages.hpp"
#include "tests/coupling/MovingGrainsInLiquid.hpp"
#include "tests/io/MemoryState.hpp"

namespace bedshear {
namespace {

// A writer that stores the held time as the older format did: one entry a grain under
// virtual_mass/ledger, no virtual_mass/held_time. Its velocities are those of another state, so
// that a load which took any of them would show.
class OlderFormat final : public StateWriter {
 public:
  OlderFormat(StateWriter& to, std::size_t grains) : to_(to), grains_(grains) {}
  void put(const std::string& n, const std::vector<double>& d) override {
    if (n == "virtual_mass/held_time") {
      to_.put("virtual_mass/ledger", std::vector<double>(3 * grains_, d.at(0)));
    } else if (n == "virtual_mass/vref") {
      std::vector<double> other = d;
      for (double& v : other) v += 1.0;
      to_.put(n, other);
    } else {
      to_.put(n, d);
    }
  }
  void put(const std::string& n, const std::vector<std::int64_t>& d) override { to_.put(n, d); }

 private:
  StateWriter& to_;
  std::size_t grains_;
};

Simulation grains_in_liquid() {
  return test::moving_grains_in_liquid([](System& sys) { return make_effect<VirtualMass>(sys); },
                                       11, 5);
}

TEST(VirtualMassCheckpoint, OlderFormatIsRefusedAndLeavesTheStateAsItWas) {
  Simulation sim = grains_in_liquid();
  sim.initialise();
  for (int s = 0; s < 15; ++s) sim.step();  // mid-interval: a held time of 5 DEM steps
  Effect& vm = *sim.find("virtual_mass");
  test::MemoryState current, older, after;
  vm.save(current);
  OlderFormat filter(older, sim.system().grains.size());
  vm.save(filter);
  ASSERT_TRUE(older.has("virtual_mass/ledger"));
  ASSERT_FALSE(older.has("virtual_mass/held_time"));

  const std::string msg = test::message_of([&] { vm.load(older); });
  EXPECT_TRUE(test::has(msg, "virtual_mass")) << msg;
  EXPECT_TRUE(test::has(msg, "held_time")) << msg;
  EXPECT_TRUE(test::has(msg, "restart from a checkpoint written by this version")) << msg;

  // Nothing of the refused checkpoint was taken: the state saves as before, bit for bit.
  vm.save(after);
  for (const char* k : {"virtual_mass/vref", "virtual_mass/pending", "virtual_mass/dudt",
                        "virtual_mass/held_time", "virtual_mass/eval_weight"})
    EXPECT_EQ(after.get_real(k), current.get_real(k)) << k;

  // The current format restores, and the run goes on from it.
  vm.load(current);
  for (int s = 0; s < 20; ++s) sim.step();
  for (const Vec3& v : sim.system().grains.velocity)
    EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
}

}  // namespace
}  // namespace bedshear
