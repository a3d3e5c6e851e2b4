#pragma once
// Thirty moving grains in the mock liquid of a small periodic box, Gaussian void fraction, with
// one coupling force: the state the coupling effects' checkpoint tests save and restore.
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "coupling/VoidFraction.hpp"
#include "sim/MakeEffect.hpp"
#include "sim/Simulation.hpp"
#include "tests/coupling/MockLiquid.hpp"
#include "tests/coupling/TestGrains.hpp"

namespace bedshear::test {

inline Simulation moving_grains_in_liquid(
    const std::function<std::unique_ptr<Effect>(System&)>& force, unsigned position_seed,
    unsigned velocity_seed) {
  System sys;
  const Grid grid = Grid::box({0, 0, 0}, {0.012, 0.009, 0.015}, 6, 5, 7, 1.0, true);
  sys.domain.lo = grid.lo;
  sys.domain.hi = grid.hi;
  sys.domain.periodic[0] = sys.domain.periodic[1] = true;
  sys.grains = random_grains(grid, 30, 0.002, position_seed);
  random_vectors(sys.grains.velocity, {0.05, 0.05, 0.05}, velocity_seed);
  sys.clock.dt = 1e-5;
  sys.clock.coupling_interval = 10;
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(std::make_unique<MockLiquid>(sys, grid, false));
  effects.push_back(make_effect<VoidFraction>(sys, {{"kernel", std::string("gaussian")}}));
  effects.push_back(force(sys));
  return Simulation(std::move(sys), std::move(effects));
}

}  // namespace bedshear::test
