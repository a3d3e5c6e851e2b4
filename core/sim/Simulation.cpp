#include "sim/Simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "sim/StateCheck.hpp"
#include "sim/VelocityVerlet.hpp"

namespace bedshear {

Simulation::Simulation(System system, std::vector<std::unique_ptr<Effect>> effects)
    : sys_(std::move(system)), effects_(std::move(effects)) {
  // The order within a phase is the names' (Effect.hpp): independent of how effects were listed.
  std::stable_sort(effects_.begin(), effects_.end(),
                   [](const auto& a, const auto& b) { return a->name() < b->name(); });
  set_profiling(false);  // sizes the profile to the effects
}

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

void Simulation::set_profiling(bool on) {
  profiling_ = on;
  sync_profile();
}

void Simulation::sync_profile() {
  if (cost_.effects.size() == effects_.size()) return;  // effects() may have been edited
  cost_ = {};
  for (const auto& e : effects_)
    cost_.effects.push_back({std::string(e->name()), e->liquid_side()});
}

template <class F>
void Simulation::timed(double& total, F&& f) {
  if (!profiling_) {
    f();
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  f();
  total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Simulation::compute_grain_forces(bool record) {
  if (!record) {
    for (std::size_t k = 0; k < effects_.size(); ++k)
      timed(cost_.effects[k].grain_forces, [&] { effects_[k]->add_grain_forces(sys_); });
    for (std::size_t k = 0; k < effects_.size(); ++k)
      timed(cost_.effects[k].grain_forces, [&] { effects_[k]->grain_forces_added(sys_); });
    return;
  }
  std::vector<Vec3>& f = sys_.grains.force;
  std::vector<Vec3> before;
  recorded_.clear();
  std::vector<const Effect*> by;
  for (std::size_t k = 0; k < effects_.size(); ++k) {
    Effect* e = effects_[k].get();
    GrainForce what = e->grain_force();
    if (what.name.empty()) {
      e->add_grain_forces(sys_);
      continue;
    }
    before = f;
    e->add_grain_forces(sys_);
    std::vector<Vec3> part(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) part[i] = f[i] - before[i];
    if (k < held_parts_.size() && held_parts_[k].size() == part.size())
      for (std::size_t i = 0; i < part.size(); ++i) part[i] += held_parts_[k][i];
    recorded_.push_back({std::move(what), std::move(part)});
    by.push_back(e);
  }
  for (std::size_t k = 0; k < by.size(); ++k) by[k]->complete_grain_force(sys_, recorded_[k].force);
  for (auto& e : effects_) e->grain_forces_added(sys_);
}

void Simulation::fluid_step(bool advance) {
  const std::size_t n = effects_.size();
  const double dt = sys_.clock.fluid_dt();
  for (std::size_t k = 0; k < n; ++k)
    timed(cost_.effects[k].to_cells, [&] { effects_[k]->grains_to_cells(sys_); });
  sys_.fluid->clear_exchange();
  for (std::size_t k = 0; k < n; ++k)
    timed(cost_.effects[k].to_cells, [&] { effects_[k]->add_exchange(sys_); });
  if (advance) {
    for (std::size_t k = 0; k < n; ++k)
      timed(cost_.effects[k].fluid, [&] { effects_[k]->advance_fluid(sys_, dt); });
    for (std::size_t k = 0; k < n; ++k)
      timed(cost_.effects[k].fluid, [&] { effects_[k]->fluid_advanced(sys_, dt); });
    ++cost_.fluid_steps;
  }
  for (std::size_t k = 0; k < n; ++k)
    timed(cost_.effects[k].to_grains, [&] { effects_[k]->cells_to_grains(sys_); });
  hold_grain_forces(!advance || record_next_);
}

void Simulation::hold_grain_forces(bool record) {
  std::vector<Vec3>& held = sys_.grains.held_force;
  held.assign(sys_.grains.size(), Vec3{});
  held_parts_.assign(record ? effects_.size() : 0, {});
  std::vector<Vec3> before;
  for (std::size_t k = 0; k < effects_.size(); ++k) {
    timed(cost_.effects[k].to_grains, [&] {
      // The record takes each effect's share as the change it made: the sums stay those of the
      // steps that record nothing.
      const bool share = record && !effects_[k]->grain_force().name.empty();
      if (share) before = held;
      effects_[k]->hold_grain_forces(sys_);
      if (!share) return;
      std::vector<Vec3>& part = held_parts_[k];
      part.resize(held.size());
      for (std::size_t i = 0; i < held.size(); ++i) part[i] = held[i] - before[i];
    });
  }
}

void Simulation::reorder(const Permutation& p) {
  if (p.empty()) return;
  sys_.grains.permute(p);
  for (auto& e : effects_) e->reorder(sys_, p);
  for (auto& r : recorded_) permute(r.force, p);
  for (auto& h : held_parts_) permute(h, p);
  ++reorders_;
}

void Simulation::keep_grain_order() {
  if (!keep_order_) return;
  for (auto& e : effects_) reorder(e->wanted_order(sys_));
}

void Simulation::initialise() {
  sync_profile();
  for (auto& e : effects_) e->setup(sys_);
  sys_.grains.velocity_estimate = sys_.grains.velocity;  // the state's own time: v* = v(0)
  sys_.grains.omega_estimate = sys_.grains.omega;
  if (sys_.fluid) fluid_step(false);  // the exchange and samples of the initial state
  sys_.grains.clear_forces();         // as after the first half of every step
  sys_.keep_contact_forces = true;
  compute_grain_forces(true);
  keep_grain_order();
  initialised_ = true;
}

void Simulation::resume() {
  for (auto& e : effects_) e->setup(sys_);
  initialised_ = true;
}

void Simulation::step(bool keep_contact_forces) {
  if (!initialised_) initialise();
  sync_profile();
  Clock& c = sys_.clock;
  if (sys_.fluid) fluid_step(true);
  for (int s = 0; s < c.coupling_interval; ++s) {
    if (!sys_.grains.empty()) {
      timed(cost_.integrator, [&] {
        verlet_first_half(sys_);
        sys_.grains.clear_forces();
      });
      const bool last = s + 1 == c.coupling_interval;
      sys_.keep_contact_forces = keep_contact_forces && last;
      compute_grain_forces(record_next_ && last);
      timed(cost_.integrator, [&] { verlet_second_half(sys_); });
      timed(cost_.reorder, [&] { keep_grain_order(); });
    }
    ++cost_.dem_steps;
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
    // The last step is recorded too: its state is the run's final output.
    record_next_ = n + 1 == max_steps || sys_.clock.time + sys_.clock.fluid_dt() + tol >= end_time;
    for (auto* o : observers) record_next_ = record_next_ || o->wants_grain_forces(sys_);
    step(record_next_);
    ++n;
    check_state(sys_);  // before any observer writes it
    for (auto* o : observers) o->observe(sys_, effects_);
  }
  for (auto* o : observers) o->finish(sys_, effects_);
}

}  // namespace bedshear
