#include "coupling/Drag.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/Error.hpp"
#include "common/Flatten.hpp"
#include "coupling/CouplingState.hpp"
#include "coupling/DragAnswer.hpp"

namespace bedshear {

SectionSchema Drag::schema() {
  return {"drag",
          "Drag on the grains, F = K (u_f - v_p), and its reaction on the liquid (implicit).",
          {choice("law", drag_law_names(),
                  "difelice: Di Felice 1994 as CFDEM; kochhill: Koch & Hill 2001; gidaspow: "
                  "Ergun/Wen-Yu (Gidaspow 1994); beetstra: Beetstra et al. 2007; stokes: 3 pi mu d")
               .def(std::string("difelice")),
           boolean("two_way", "false: the liquid does not feel the drag (one-way, for checks)")
               .def(true),
           choice("return_flow", {"implicit", "lagged"},
                  "implicit: the grains feel at once the return flow their own velocity change "
                  "drives through a packed bed (drag K (1-alpha)/alpha and, with "
                  "pressure_gradient, K (1-alpha)/alpha^2 on dv_p since the fluid step); lagged: "
                  "the liquid answers a fluid step later (unstable in a settled bed when "
                  "dt_f K/(m alpha^2) >> 1)")
               .def(std::string("implicit")),
           choice("self_induced", self_induced_names(),
                  "none: the drag sees the liquid velocity sampled at the grain; balachandar2019: "
                  "minus the grain's own disturbance (Balachandar, Liu & Lakhote 2019, unsteady "
                  "Stokes), for isolated or dilute grains: it over-corrects in beds "
                  "(docs/coupling.md)")
               .def(std::string("none"))},
          {"fluid"}};
}

Drag::Drag(const Params& p, System& sys)
    : law_(make_drag_law(p.text("law"), "drag.law")),
      two_way_(p.boolean("two_way")),
      implicit_return_(p.text("return_flow") == "implicit"),
      self_(make_self_induced(p.text("self_induced"), "drag.self_induced")),
      rf_(std::make_shared<ReturnFlow>()) {
  coupling_state(sys).return_flow = rf_;
}

void Drag::resize(System& sys) {
  const std::size_t n = sys.grains.size();
  if (k_.size() == n) return;
  ReturnFlow& rf = *rf_;
  k_.assign(n, 0.0);
  rf.drag_k.assign(n, 0.0);
  rf.vseen.assign(n, {});
  rf.vsum.assign(n, {});
  uf_.assign(n, {});
  vref_.assign(n, {});
  ledger_.assign(n, {});
  pending_.assign(n, {});
  us_.assign(n, {});
  if (self_) self_->resize(n);
  promised_dt_ = 0;
}

void Drag::add_exchange(System& sys) {
  FluidField& f = *sys.fluid;
  const GrainSet& g = sys.grains;
  resize(sys);
  if (g.empty()) return;
  const GrainWeights& w = grain_weights(sys);
  const double dt_next = sys.clock.fluid_dt();
  ReturnFlow& rf = *rf_;
  rf.pressure_k.assign(implicit_return_ ? g.size() : 0, 0.0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    // What the grain got during the last interval minus what the liquid gave for it.
    if (!g.fixed[i]) pending_[i] += ledger_[i] - (promised_dt_ * k_[i]) * (uf_[i] - vref_[i]);
    double alpha = 0;
    Vec3 u_sampled;
    w.sample(i, f.alpha, alpha, f.u, u_sampled);
    const double a = std::clamp(alpha, 1e-6, 1.0);
    if (self_) {
      const double s2 = spread_variance(w, i, g.position[i], f.grid);
      // The grain pushed the liquid with minus the drag it received over the interval.
      if (promised_dt_ > 0)
        self_->advance(i, (-1.0 / promised_dt_) * ledger_[i], promised_dt_, s2,
                       f.viscosity / f.density);
      us_[i] = self_->velocity(i, s2, f.density, a);
    }
    ledger_[i] = {};
    const Vec3 u = u_sampled - us_[i];
    // The liquid's continuity saw the grains move over the last interval (alpha's change), so
    // the return flow it drives answers their mean velocity then, not v(t_n).
    rf.vseen[i] =
        rf.count > 0 ? (1.0 / static_cast<double>(rf.count)) * rf.vsum[i] : g.motion_velocity(i);
    rf.vsum[i] = {};
    // The liquid drags towards that same mean: a sample v(t_n) of a grain rattling on its
    // contacts (period ~2 fluid steps in a settled bed) is in phase opposition to the alpha
    // change the liquid sees, and the two together drive the rattling (docs/coupling.md).
    const Vec3 v = rf.vseen[i];
    k_[i] = law_->coefficient({2 * g.radius[i], a, norm(u - v), f.density, f.viscosity});
    vref_[i] = v;
    uf_[i] = u;
    // A packed bed's alpha: below the densest packing alpha only reflects cells smaller than
    // a grain.
    const double ab = std::max(a, kDensestPackingAlpha);
    rf.drag_k[i] = implicit_return_ && !g.fixed[i] ? k_[i] * (1 - ab) / ab : 0.0;
    if (implicit_return_) rf.pressure_k[i] = rf.drag_k[i] / ab;
    if (two_way_) {
      w.spread(i, k_[i], f.beta, k_[i] * (v + us_[i]), f.beta_up, (-1.0 / dt_next) * pending_[i],
               f.explicit_force);
    }
  }
  promised_dt_ = 0;
  rf.count = 0;
}

void Drag::fluid_advanced(System&, double dt) {
  // The liquid has now taken beta u - beta_up over dt, and the pending corrections with it.
  if (two_way_) {
    promised_dt_ += dt;
    std::fill(pending_.begin(), pending_.end(), Vec3{});
  }
}

void Drag::grains_to_cells(System&) {
  // The interval's totals for the pressure gradient to hand to the liquid, with the interval's
  // coefficients (add_exchange replaces them); the drift's time integral restarts.
  ReturnFlow& rf = *rf_;
  rf.impulse = rf.pending_impulse();
  rf.liquid_z.assign(rf.drift_time.size(), 0.0);
  for (std::size_t i = 0; i < rf.drift_time.size() && i < rf.drag_k.size(); ++i)
    rf.liquid_z[i] = rf.owed_liquid_z(i);
  std::fill(rf.drift_time.begin(), rf.drift_time.end(), Vec3{});
}

void Drag::cells_to_grains(System& sys) {
  const GrainSet& g = sys.grains;
  resize(sys);
  if (g.empty()) return;
  // The velocity the liquid's drag acted on: the grains then get exactly the opposite.
  const std::vector<Vec3>& u = fluid_at_grains(sys, &FluidField::u_exchange);
  for (std::size_t i = 0; i < g.size(); ++i) uf_[i] = u[i] - us_[i];
}

void Drag::add_grain_forces(System& sys) {
  GrainSet& g = sys.grains;
  ReturnFlow& rf = *rf_;
  rf.answered = false;
  if (!sys.fluid || k_.size() != g.size()) return;
  const double h = eval_weight_ * sys.clock.dt;
  const bool pressure =
      coupling_state(sys).return_flow_pressure && rf.pressure_k.size() == g.size();
  if (pressure && rf.drift_time.size() != g.size()) rf.drift_time.assign(g.size(), Vec3{});
  drag_answer(g, rf, k_, uf_, ledger_, h, pressure);
  rf.answered = pressure;
  ++rf.count;
  eval_weight_ = 1.0;
}

void Drag::complete_grain_force(const System&, std::vector<Vec3>& f) const {
  // The pressure's part of the return flow belongs to the pressure gradient's record.
  const ReturnFlow& rf = *rf_;
  if (!rf.answered) return;
  for (std::size_t i = 0; i < f.size(); ++i) f[i] += rf.pressure_force(i);
}

StepLimit Drag::step_limit(const System& sys) const {
  const GrainSet& g = sys.grains;
  if (!sys.fluid || g.empty()) return {};
  // The grains take the drag explicitly: a velocity relaxing to the liquid's in m/K overshoots
  // and grows with a step above 2 m/K. K is smallest for a grain alone and at rest (alpha = 1,
  // no slip), so this bound holds in any bed.
  double relax = std::numeric_limits<double>::infinity();
  std::size_t s = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double K =
        law_->coefficient({2 * g.radius[i], 1.0, 0.0, sys.fluid->density, sys.fluid->viscosity});
    if (g.mass[i] / K < relax) {
      relax = g.mass[i] / K;
      s = i;
    }
  }
  StepLimit lim;
  lim.refuse = lim.warn = 2 * relax;
  lim.reason = fmt::format(
      "drag: a grain of d = {:.3g} mm relaxes to the liquid's velocity in m/K = {:.3g} s "
      "(viscosity {:g} Pa s); the explicit step is unstable above 2 m/K",
      2e3 * g.radius[s], relax, sys.fluid->viscosity);
  return lim;
}

namespace {
// Above this solid fraction (layers of the box two grain diameters high) the grains are a bed
// or a suspension, not isolated: there balachandar2019 removes far more than a grain's own
// disturbance (docs/coupling.md, "The grain's own disturbance").
constexpr double kDiluteSolidFraction = 0.1;
}  // namespace

std::vector<std::string> Drag::advice(const System& sys) const {
  const GrainSet& g = sys.grains;
  if (!self_ || g.empty()) return {};
  double d = 0;
  for (double r : g.radius) d = std::max(d, 2 * r);
  const Domain& dom = sys.domain;
  const double layer = 2 * d, area = (dom.hi.x - dom.lo.x) * (dom.hi.y - dom.lo.y);
  const auto layers = static_cast<std::size_t>(std::ceil((dom.hi.z - dom.lo.z) / layer));
  std::vector<double> solid(std::max<std::size_t>(layers, 1), 0.0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double z = std::clamp(g.position[i].z - dom.lo.z, 0.0, dom.hi.z - dom.lo.z);
    solid[std::min(solid.size() - 1, static_cast<std::size_t>(z / layer))] += g.volume(i);
  }
  const double phi = *std::max_element(solid.begin(), solid.end()) / (layer * area);
  if (phi <= kDiluteSolidFraction) return {};
  return {fmt::format(
      "self_induced = \"{}\" is for isolated or dilute grains, but the grains fill up to "
      "phi = {:.2f} of a layer {:.3g} mm high (above {:g}): in a suspension the correction "
      "slows settling about 4x, and in a packed bed it can push grains through a wall; use "
      "self_induced = \"none\" for beds",
      "balachandar2019", phi, 1e3 * layer, kDiluteSolidFraction)};
}

Vec3 Drag::pending_impulse(const System& sys) const {
  Vec3 s;
  for (std::size_t i = 0; i < k_.size() && i < sys.grains.size(); ++i)
    if (!sys.grains.fixed[i])
      s += pending_[i] + ledger_[i] - (promised_dt_ * k_[i]) * (uf_[i] - vref_[i]);
  return s;
}

void Drag::probe(const System& sys, std::map<std::string, double>& out) const {
  Vec3 F;
  double kmax = 0;
  const ReturnFlow& rf = *rf_;
  // No evaluation yet in this interval (or a checkpoint from before the count): no drift.
  const bool drifts = rf.count > 0 && rf.drag_k.size() == k_.size();
  for (std::size_t i = 0; i < k_.size() && i < sys.grains.size(); ++i) {
    const Vec3 v = sys.grains.motion_velocity(i);
    const Vec3 drift =
        drifts ? (1.0 / static_cast<double>(rf.count)) * rf.vsum[i] - rf.vseen[i] : Vec3{};
    F += k_[i] * (uf_[i] - v) - (drifts ? rf.drag_k[i] : 0.0) * drift;
    kmax = std::max(kmax, k_[i]);
  }
  out["drag/force_x"] = F.x;
  out["drag/force_y"] = F.y;
  out["drag/force_z"] = F.z;
  out["drag/max_coefficient"] = kmax;
}

void Drag::save(StateWriter& w) const {
  w.put("drag/k", k_);
  w.put("drag/uf", flatten(uf_));
  w.put("drag/vref", flatten(vref_));
  w.put("drag/ledger", flatten(ledger_));
  w.put("drag/pending", flatten(pending_));
  w.put("drag/promised_dt", std::vector<double>{promised_dt_});
  w.put("drag/eval_weight", std::vector<double>{eval_weight_});
  const ReturnFlow& rf = *rf_;
  w.put("drag/vseen", flatten(rf.vseen));
  w.put("drag/vsum", flatten(rf.vsum));
  w.put("drag/vsum_count", std::vector<double>{static_cast<double>(rf.count)});
  // The interval's coefficients too: the next fluid step's totals for the liquid are taken with
  // them (grains_to_cells), before add_exchange replaces them.
  w.put("drag/drift_time", flatten(rf.drift_time));
  w.put("drag/return_drag_k", rf.drag_k);
  w.put("drag/return_pressure_k", rf.pressure_k);
  if (self_) {
    w.put("drag/self_velocity", flatten(us_));
    self_->save(w, "drag/self_induced_");
  }
}

void Drag::load(const StateReader& r) {
  if (!r.has("drag/k")) return;
  // Checkpoints before the one pass kept the pressure part's impulse under pressure_gradient/,
  // as a total that cannot be split back into the grains' drift. Checked before anything is
  // restored: a refused checkpoint leaves the effect as it was.
  if (r.has("pressure_gradient/return_impulse") && !r.has("drag/drift_time"))
    throw InputError("drag", "the checkpoint keeps the return flow's impulse in the older form",
                     "restart from a checkpoint written by this version of bedshear, or rerun");
  k_ = r.get_real("drag/k");
  uf_ = unflatten(r.get_real("drag/uf"));
  vref_ = unflatten(r.get_real("drag/vref"));
  ledger_ = unflatten(r.get_real("drag/ledger"));
  pending_ = unflatten(r.get_real("drag/pending"));
  promised_dt_ = r.get_real("drag/promised_dt").at(0);
  // A restart evaluates no forces before its first step: the weight goes on as it was.
  eval_weight_ = r.get_real("drag/eval_weight").at(0);
  const std::size_t n = k_.size();
  ReturnFlow& rf = *rf_;
  rf.drag_k.assign(n, 0.0);  // recomputed by add_exchange before the next grain force
  rf.pressure_k.clear();
  if (r.has("drag/return_drag_k")) {
    rf.drag_k = r.get_real("drag/return_drag_k");
    rf.pressure_k = r.get_real("drag/return_pressure_k");
  }
  rf.vseen.assign(n, {});
  rf.vsum.assign(n, {});
  rf.count = 0;
  if (r.has("drag/vsum")) {
    rf.vseen = unflatten(r.get_real("drag/vseen"));
    rf.vsum = unflatten(r.get_real("drag/vsum"));
    rf.count = static_cast<long long>(r.get_real("drag/vsum_count").at(0));
  }
  rf.drift_time.clear();
  if (r.has("drag/drift_time")) rf.drift_time = unflatten(r.get_real("drag/drift_time"));
  rf.impulse = {};
  rf.liquid_z.clear();
  us_.assign(n, {});
  if (self_ && r.has("drag/self_velocity")) {
    us_ = unflatten(r.get_real("drag/self_velocity"));
    self_->load(r, "drag/self_induced_");
  }
  if (uf_.size() != n || vref_.size() != n || rf.vsum.size() != n || rf.vseen.size() != n ||
      ledger_.size() != n || pending_.size() != n || us_.size() != n || rf.drag_k.size() != n ||
      (!rf.pressure_k.empty() && rf.pressure_k.size() != n) ||
      (!rf.drift_time.empty() && rf.drift_time.size() != n))
    throw InputError("drag", "the saved drag arrays differ in length",
                     "restart from a checkpoint written by a run of this scene");
}

void Drag::reorder(System& /*sys*/, const Permutation& p) {
  permute(k_, p);
  ReturnFlow& rf = *rf_;
  permute(rf.drag_k, p);
  permute(rf.pressure_k, p);
  permute(rf.vseen, p);
  permute(rf.vsum, p);
  permute(rf.drift_time, p);
  permute(uf_, p);
  permute(vref_, p);
  permute(ledger_, p);
  permute(pending_, p);
  permute(us_, p);
  if (self_) self_->reorder(p);
}

}  // namespace bedshear
