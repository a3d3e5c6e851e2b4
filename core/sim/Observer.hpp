#pragma once
// What watches a run: the time loop (Simulation) calls its observers at the end of fluid steps.
#include <memory>
#include <vector>

#include "sim/Effect.hpp"

namespace bedshear {

// Sees the state at the end of fluid steps; output, checkpoints and probes are observers.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void start(const System&, const std::vector<std::unique_ptr<Effect>>&) {}
  virtual void observe(const System&, const std::vector<std::unique_ptr<Effect>>&) = 0;
  // Whether the observation after the next fluid step needs the per-grain force record and the
  // contacts' forces (Simulation::step's keep_contact_forces).
  virtual bool wants_grain_forces(const System&) const { return false; }
  virtual void finish(const System&, const std::vector<std::unique_ptr<Effect>>&) {}
};

}  // namespace bedshear
