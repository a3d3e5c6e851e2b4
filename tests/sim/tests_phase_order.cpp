// The phase order is declared (sim/Effect.hpp), not implied by the order of lines: listing the
// registry's effects in another order gives the same bits, and running the effects of each phase
// in another order gives the same physics (no effect reads within a phase what another writes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "coupling/Drag.hpp"
#include "coupling/PressureGradientForce.hpp"
#include "coupling/VirtualMass.hpp"
#include "coupling/ViscousForce.hpp"
#include "coupling/VoidFraction.hpp"
#include "dem/Contacts.hpp"
#include "dem/Gravity.hpp"
#include "dem/Walls.hpp"
#include "effects/Registry.hpp"
#include "fluid/FluidEffect.hpp"
#include "probes/FlowRate.hpp"
#include "probes/FluidVelocity.hpp"
#include "probes/Momentum.hpp"
#include "probes/WallForce.hpp"
#include "scene/Build.hpp"
#include "scene/SceneReader.hpp"

using namespace bedshear;

namespace {

// Every effect and probe on a small sheared bed: grains in contact with each other and the
// floor, a liquid with drag, a lid in motion.
const char* kScene = R"(
[domain]
size = [0.012, 0.012, 0.012]
periodic_x = true
periodic_y = true
lid = true
lid_velocity = [[0.0, 0.05]]
[[materials]]
name = "glass"
[[grains]]
species = "large"
material = "glass"
solid_volume = 1.2e-7
diameter = 3e-3
region_lo = [0.0, 0.0, 0.0]
region_hi = [0.012, 0.012, 0.006]
seed = 3
[[grains]]
species = "small"
material = "glass"
solid_volume = 6e-8
diameter = 2e-3
region_lo = [0.0, 0.0, 0.006]
region_hi = [0.012, 0.012, 0.011]
seed = 4
[effects.gravity]
[effects.contacts]
[effects.walls]
[effects.fluid]
cells = [4, 4, 4]
[effects.void_fraction]
kernel = "gaussian"
[effects.drag]
[effects.pressure_gradient]
[effects.viscous_force]
[effects.virtual_mass]
[probes.wall_force]
[probes.momentum]
[probes.flow_rate]
x = [0.006]
[probes.fluid_velocity]
points = [[0.006, 0.006, 0.009]]
[run]
dt = 1e-6
coupling_interval = 20
end_time = 1.0
)";

// The registry's lines in reverse order.
EffectRegistry reversed_registry() {
  EffectRegistry r;
  r.add_probe<Momentum>();
  r.add_probe<FluidVelocity>();
  r.add_probe<FlowRate>();
  r.add_probe<WallForce>();
  r.add<VirtualMass>();
  r.add<ViscousForce>();
  r.add<PressureGradientForce>();
  r.add<Drag>();
  r.add<VoidFraction>();
  r.add<FluidEffect>();
  r.add<Walls>();
  r.add<Contacts>();
  r.add<Gravity>();
  return r;
}

std::unique_ptr<Simulation> build(const EffectRegistry& reg) {
  std::vector<std::string> warnings;
  return build_simulation(parse_scene(kScene, "scene.toml", reg), reg, warnings);
}

struct Outcome {
  std::vector<Vec3> x, v, omega, u;
  std::map<std::string, double> probes;
};

Outcome run(Simulation& sim, int fluid_steps) {
  for (int n = 0; n < fluid_steps; ++n) sim.step();
  Outcome o{sim.system().grains.position,
            sim.system().grains.velocity,
            sim.system().grains.omega,
            sim.system().fluid->u,
            {}};
  for (const auto& e : sim.effects()) e->probe(sim.system(), o.probes);
  return o;
}

// Largest difference relative to the largest magnitude of `a`.
double relative_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double diff = 0, scale = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff = std::max(diff, norm(a[i] - b[i]));
    scale = std::max(scale, norm(a[i]));
  }
  return scale > 0 ? diff / scale : diff;
}

constexpr int kFluidSteps = 25;  // 500 DEM steps: contacts, drag and the lid all act

}  // namespace

TEST(PhaseOrder, EffectsRunInNameOrderWhateverTheRegistrySays) {
  auto sim = build(reversed_registry());
  std::vector<std::string> names;
  for (const auto& e : sim->effects()) names.emplace_back(e->name());
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(names.size(), 13u);
}

TEST(PhaseOrder, ReorderingTheRegistryLinesChangesNoBit) {
  auto a = build(builtin_effects());
  auto b = build(reversed_registry());
  const Outcome oa = run(*a, kFluidSteps), ob = run(*b, kFluidSteps);
  ASSERT_FALSE(oa.x.empty());
  EXPECT_EQ(oa.x, ob.x);
  EXPECT_EQ(oa.v, ob.v);
  EXPECT_EQ(oa.omega, ob.omega);
  EXPECT_EQ(oa.u, ob.u);
  EXPECT_EQ(oa.probes, ob.probes);
}

// Running each phase's effects in the reverse of the loop's order changes only the rounding of
// the shared sums (forces, exchange terms): the state agrees to round-off, where an effect that
// read within a phase what another writes (drag reading alpha before the void fraction wrote
// it) would differ at first order.
TEST(PhaseOrder, NoEffectDependsOnAnotherWithinAPhase) {
  auto a = build(builtin_effects());
  auto b = build(builtin_effects());
  std::reverse(b->effects().begin(), b->effects().end());
  const Outcome oa = run(*a, kFluidSteps), ob = run(*b, kFluidSteps);
  ASSERT_GT(norm(oa.v[0]), 0.0);
  // Each step rounds differently by ~1e-16; contacts amplify it, over 500 steps, by far less
  // than 1e6.
  EXPECT_LT(relative_difference(oa.x, ob.x), 1e-10);
  EXPECT_LT(relative_difference(oa.v, ob.v), 1e-10);
  EXPECT_LT(relative_difference(oa.u, ob.u), 1e-10);
  ASSERT_EQ(oa.probes.size(), ob.probes.size());
  for (const auto& [k, va] : oa.probes) {
    const double vb = ob.probes.at(k);
    EXPECT_NEAR(va, vb, 1e-9 * std::max(1.0, std::abs(va))) << k;
  }
}
