#pragma once
// 120 grains at random in the mock liquid of a small periodic box (Gaussian void fraction, the
// drag with the given return flow, optionally the pressure-gradient force), no gravity on the
// grains: the scene of the return-flow tests. `hydrostatic`: the liquid at rest under its
// hydrostatic pressure (buoyancy lifts the grains); otherwise no pressure holds the liquid, which
// falls and drags the grains down.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "coupling/Drag.hpp"
#include "coupling/PressureGradientForce.hpp"
#include "coupling/VoidFraction.hpp"
#include "sim/MakeEffect.hpp"
#include "sim/Simulation.hpp"
#include "tests/coupling/MockLiquid.hpp"
#include "tests/coupling/TestGrains.hpp"

namespace bedshear::test {

inline Simulation grains_in_return_flow(bool hydrostatic, const std::string& return_flow,
                                        bool pressure_gradient) {
  const Grid grid = Grid::box({0, 0, 0}, {0.012, 0.009, 0.015}, 6, 5, 7, 1.5, true);
  System sys;
  sys.domain.lo = grid.lo;
  sys.domain.hi = grid.hi;
  sys.domain.periodic[0] = sys.domain.periodic[1] = true;
  sys.grains = random_grains(grid, 120, 0.002, 3);
  sys.gravity = {0, 0, -9.81};
  sys.clock.dt = 2e-5;
  sys.clock.coupling_interval = 10;
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(std::make_unique<MockLiquid>(sys, grid, hydrostatic));
  effects.push_back(make_effect<VoidFraction>(sys, {{"kernel", std::string("gaussian")}}));
  effects.push_back(make_effect<Drag>(sys, {{"return_flow", return_flow}}));
  if (pressure_gradient) effects.push_back(make_effect<PressureGradientForce>(sys));
  return Simulation(std::move(sys), std::move(effects));
}

}  // namespace bedshear::test
