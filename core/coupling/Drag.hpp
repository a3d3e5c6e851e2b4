#pragma once
// Effect `drag`: F_d = K (u_f - v_p) on every grain, with K from the chosen drag law, and its
// reaction on the liquid.
//
// Before the fluid step each grain's K is computed from alpha and the slip at the grain, and
// spread as beta = sum K w / dV, beta_up = sum K v_ref w / dV, so the solver takes the drag
// implicitly (f_exch = beta u - beta_up). v_ref is the grain's mean velocity over the interval
// before, the motion alpha's change shows the liquid's continuity: with the sample v(t_n) a
// settled bed's rattling at two fluid steps' period is dragged one way and pushed back the same
// way, and grows (docs/coupling.md, "The liquid drags towards the velocity its continuity saw").
// After it, u_f at each grain is the kernel average of the new u (the same weights). Each DEM step
// then applies K (u_f - v_p) with the grain's CURRENT velocity, which keeps grains in a dense bed
// stable at 100 DEM steps per fluid step.
//
// Because v_p changes during the DEM steps, what the grains received differs slightly from what
// the liquid gave; that difference is kept per grain and handed to the liquid (explicit_force)
// in the next fluid step, so the exchange is exactly equal and opposite over the run.
//
// Return flow (return_flow = "implicit"). In a packed bed a grain cannot move without pushing
// liquid back through its neighbours: with the bed's solid flux (1 - alpha) v_p the liquid
// returns at u = -(1 - alpha) v_p / alpha, so the drag on the grain changes by
// -K (1 - alpha)/alpha dv_p and, through the pressure that drives the return flow, the
// pressure-gradient force by -K (1 - alpha)/alpha^2 dv_p (one-dimensional continuity and the
// liquid's drag-pressure balance; their sum is the hindered-settling resistance of the mixture).
// The liquid answers only at the next fluid step, from the grains' motion over the interval
// before it; held over a step with dt_f K/(m alpha^2) >> 1 that answer overshoots and grows (a
// settled bed at the paper's 1e-4 s). "implicit" applies it at once on the drift
// dv_p = <v_p> - v_seen: <v_p> the running mean of the grain's velocity over this interval,
// v_seen its mean over the last one. It vanishes for steady grains and in clear liquid
// (alpha -> 1), and the drag part's impulse reaches the liquid by the ledger.
// docs/coupling.md, "Time stepping and stability".
//
// With a pressure-gradient force in the scene, the same pass over the grains applies the return
// flow's pressure part too (ReturnFlow): the two parts share the running mean, and one pass
// streams the grains' data once. The force record gives that part to the pressure gradient.
//
// With `self_induced`, the velocity the drag uses (on both sides) is the sampled one minus the
// grain's own disturbance (SelfInducedBalachandar2019), held over the fluid step.
#include <memory>

#include "common/Params.hpp"
#include "coupling/DragLaw.hpp"
#include "coupling/ReturnFlow.hpp"
#include "coupling/SelfInducedBalachandar2019.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

class Drag final : public Effect {
 public:
  static SectionSchema schema();
  Drag(const Params& p, System& sys);
  std::string_view name() const override { return "drag"; }
  bool liquid_side() const override { return true; }
  void grains_to_cells(System& sys) override;  // the return flow's totals of the interval
  void add_exchange(System& sys) override;
  void fluid_advanced(System& sys, double dt) override;
  void cells_to_grains(System& sys) override;
  void add_grain_forces(System& sys) override;  // with the pressure's part of the return flow
  void complete_grain_force(const System& sys, std::vector<Vec3>& f) const override;  // less it
  StepLimit step_limit(const System& sys) const override;
  std::vector<std::string> advice(const System& sys) const override;
  void probe(const System& sys, std::map<std::string, double>& out) const override;
  void reorder(System& sys, const Permutation& p) override;  // the per-grain arrays follow
  GrainForce grain_force() const override {
    return {"force_drag", "fluid", "drag on each grain, K (u_f - v_p)"};
  }
  void save(StateWriter& w) const override;
  void load(const StateReader& r) override;

  const DragLaw& law() const { return *law_; }
  // Impulse counted to the grains (the last force evaluation whole) that the liquid has not yet
  // given back, N s: grains + liquid + this = initial + external, for checks.
  Vec3 pending_impulse(const System& sys) const;

 private:
  void resize(System& sys);
  std::unique_ptr<DragLaw> law_;
  bool two_way_ = true;
  bool implicit_return_ = true;
  std::unique_ptr<SelfInducedBalachandar2019> self_;  // null: the sampled velocity as it is
  std::vector<Vec3> us_;                              // its disturbance at each grain, m/s
  std::vector<double> k_;                             // K of each grain for this fluid step, N s/m
  // The return flow's coefficients, velocities and running mean, published in the coupling
  // state for the pressure-gradient force.
  std::shared_ptr<ReturnFlow> rf_;
  std::vector<Vec3> uf_;       // fluid velocity at each grain, m/s
  std::vector<Vec3> vref_;     // grain velocity the liquid's drag used, m/s
  std::vector<Vec3> ledger_;   // impulse given to each grain since the last fluid step, N s
  std::vector<Vec3> pending_;  // correction owed to the liquid, N s
  double promised_dt_ = 0;     // the liquid took K (u_f - vref) over this time
  double eval_weight_ = 0.5;   // the first force evaluation of a run is half-applied by Verlet
};

}  // namespace bedshear
