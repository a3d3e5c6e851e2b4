#include "sim/TimeLoop.hpp"

#include <cmath>
#include <limits>

#include "sim/Integrator.hpp"
#include "sim/StateCheck.hpp"

namespace bedshear {

Simulation::Simulation(System system, std::vector<std::unique_ptr<Effect>> effects)
    : sys_(std::move(system)), effects_(std::move(effects)) {}

Effect* Simulation::find(std::string_view name) const {
  for (const auto& e : effects_)
    if (e->name() == name) return e.get();
  return nullptr;
}

StepLimit Simulation::step_limit() const {
  StepLimit all;
  for (const auto& e : effects_) {
    const StepLimit l = e->step_limit(sys_);
    // A NaN bound (from inputs that overflow) wins, so that the caller sees and refuses it.
    if (!(l.refuse >= all.refuse)) all.refuse = l.refuse;
    if (!(l.warn >= all.warn)) {
      all.warn = l.warn;
      all.reason = l.reason;
    }
  }
  return all;
}

void Simulation::compute_grain_forces() {
  for (auto& e : effects_) e->add_grain_forces(sys_);
}

void Simulation::initialise() {
  for (auto& e : effects_) e->setup(sys_);
  sys_.grains.velocity_estimate = sys_.grains.velocity;  // the state's own time: v* = v(0)
  sys_.grains.omega_estimate = sys_.grains.omega;
  if (sys_.fluid) {
    for (auto& e : effects_) e->before_fluid(sys_);
    for (auto& e : effects_) e->after_fluid(sys_);
  }
  sys_.grains.clear_forces();  // in a step, the first half of the integrator clears them
  compute_grain_forces();
  initialised_ = true;
}

void Simulation::resume() {
  for (auto& e : effects_) e->setup(sys_);
  initialised_ = true;
}

void Simulation::step() {
  if (!initialised_) initialise();
  Clock& c = sys_.clock;
  if (sys_.fluid) {
    for (auto& e : effects_) e->before_fluid(sys_);
    for (auto& e : effects_) e->advance_fluid(sys_, c.fluid_dt());
    for (auto& e : effects_) e->after_fluid(sys_);
  }
  for (int s = 0; s < c.coupling_interval; ++s) {
    if (!sys_.grains.empty()) {
      verlet_first_half(sys_);
      compute_grain_forces();
      verlet_second_half(sys_);
    }
    ++c.step;
    // Time from the step count, so long runs do not accumulate round-off.
    c.time = static_cast<double>(c.step) * c.dt;
  }
}

void Simulation::run(double end_time, long long max_steps,
                     const std::vector<Observer*>& observers) {
  if (!initialised_) initialise();
  for (auto* o : observers) o->start(sys_, effects_);
  long long n = 0;
  const double tol = 0.5 * sys_.clock.dt;
  while (sys_.clock.time + tol < end_time && n < max_steps) {
    step();
    ++n;
    check_state(sys_);  // before any observer writes it
    for (auto* o : observers) o->observe(sys_, effects_);
  }
  for (auto* o : observers) o->finish(sys_, effects_);
}

}  // namespace bedshear
