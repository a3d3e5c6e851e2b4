#include "coupling/PressureGradientForce.hpp"

#include "common/Error.hpp"
#include "common/Flatten.hpp"
#include "coupling/CouplingState.hpp"
#include "coupling/FluidSample.hpp"

namespace bedshear {

SectionSchema PressureGradientForce::schema() {
  return {"pressure_gradient",
          "Pressure-gradient force -V_p grad p on the grains (includes buoyancy).",
          {},
          {"fluid"}};
}

void PressureGradientForce::add_exchange(System& sys) {
  FluidField& f = *sys.fluid;
  const double dt = sys.clock.fluid_dt();
  // Along z the walls hold the whole return-flow answer the grains took at once, its drag as its
  // pressure. The drag's ledger hands the liquid the reaction of that drag (so the drag exchange
  // stays exact); here the liquid gets it back, where the grains are. Otherwise the liquid, held
  // by continuity in a packed bed, turns that reaction into pressure a fluid step late and the
  // grains feel the answer twice: a lagged gain that grew a settled bed's rattling under
  // backward Euler (docs/coupling.md).
  if (liquid_z_.size() == sys.grains.size() && !liquid_z_.empty()) {
    const GrainWeights& w = grain_weights(sys);
    for (std::size_t i = 0; i < liquid_z_.size(); ++i)
      if (liquid_z_[i] != 0) w.spread(i, Vec3{0, 0, liquid_z_[i] / dt}, f.explicit_force);
  }
  // Along the periodic directions the pressure's force sums to zero over the box, so the return
  // flow's answer given to the grains since the last fluid step goes to the liquid over this
  // step, spread by liquid volume (as a uniform mean pressure gradient would push it). Along z
  // the walls carry the pressure's momentum: given to the liquid there as a reaction it would
  // raise a hydrostatic pressure that pushes the grains again, and that feedback grows
  // (measured).
  if (impulse_ == Vec3{}) return;
  const std::vector<double>& vol = cell_volumes(sys);
  double liquid = 0;
  for (std::size_t c = 0; c < vol.size(); ++c) liquid += f.alpha[c] * vol[c];
  Vec3 density = (-1.0 / (dt * liquid)) * impulse_;
  density.z = 0;
  for (std::size_t c = 0; c < vol.size(); ++c) f.explicit_force[c] += f.alpha[c] * density;
}

void PressureGradientForce::fluid_advanced(System&, double) {
  given_z_ += impulse_.z;
  impulse_ = {};
  for (double& j : liquid_z_) {
    given_liquid_z_ += j;
    j = 0;
  }
}

void PressureGradientForce::probe(const System&, std::map<std::string, double>& out) const {
  out["pressure_gradient/return_impulse_z"] = given_z_ + impulse_.z;
  double owed = 0;
  for (double j : liquid_z_) owed += j;
  out["pressure_gradient/liquid_impulse_z"] = given_liquid_z_ + owed;
}

void PressureGradientForce::cells_to_grains(System& sys) {
  sample_at_grains(sys, sys.fluid->grad_p, grad_p_);
  const CouplingState& cs = coupling_state(sys);
  kr_ = cs.return_flow_k;
  vref_ = cs.return_flow_vref;
  kl_ = cs.return_flow_liquid_k;
  vsum_.assign(kr_.size(), Vec3{});
  vcount_ = 0;
}

void PressureGradientForce::hold_grain_forces(System& sys) {
  GrainSet& g = sys.grains;
  if (grad_p_.size() != g.size()) return;
  for (std::size_t i = 0; i < g.size(); ++i) g.held_force[i] -= g.volume(i) * grad_p_[i];
}

void PressureGradientForce::add_grain_forces(System& sys) {
  GrainSet& g = sys.grains;
  if (grad_p_.size() != g.size()) return;
  if (kr_.size() != g.size()) {
    eval_weight_ = 1.0;
    return;
  }
  const double h = eval_weight_ * sys.clock.dt;
  const double mean = 1.0 / static_cast<double>(vcount_ + 1);
  Vec3 impulse = impulse_;
  if (liquid_z_.size() != g.size()) liquid_z_.assign(g.size(), 0.0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const Vec3 v = g.motion_velocity(i);
    vsum_[i] += v;
    const Vec3 drift = mean * vsum_[i] - vref_[i];
    const Vec3 F = kr_[i] * drift;
    g.force[i] -= F;
    impulse -= h * F;
    if (i < kl_.size()) liquid_z_[i] -= h * kl_[i] * drift.z;
  }
  impulse_ = impulse;
  ++vcount_;
  eval_weight_ = 1.0;
}

void PressureGradientForce::reorder(System& /*sys*/, const Permutation& p) {
  permute(grad_p_, p);
  permute(kr_, p);
  permute(vref_, p);
  permute(vsum_, p);
  permute(kl_, p);
  permute(liquid_z_, p);
}

void PressureGradientForce::save(StateWriter& w) const {
  w.put("pressure_gradient/return_impulse",
        std::vector<double>{impulse_.x, impulse_.y, impulse_.z});
  w.put("pressure_gradient/eval_weight", std::vector<double>{eval_weight_});
  w.put("pressure_gradient/given_z", std::vector<double>{given_z_});
  w.put("pressure_gradient/vsum", flatten(vsum_));
  w.put("pressure_gradient/vcount", std::vector<double>{static_cast<double>(vcount_)});
  w.put("pressure_gradient/liquid_z", liquid_z_);
  w.put("pressure_gradient/given_liquid_z", std::vector<double>{given_liquid_z_});
}

void PressureGradientForce::load(const StateReader& r) {
  if (!r.has("pressure_gradient/return_impulse")) return;
  const std::vector<double> j = r.get_real("pressure_gradient/return_impulse");
  if (j.size() != 3)
    throw InputError("pressure_gradient", "the saved return-flow impulse is not a vector",
                     "restart from a checkpoint written by a run of this scene");
  impulse_ = {j[0], j[1], j[2]};
  eval_weight_ = r.get_real("pressure_gradient/eval_weight").at(0);
  given_z_ = r.get_real("pressure_gradient/given_z").at(0);
  vsum_ = unflatten(r.get_real("pressure_gradient/vsum"));
  vcount_ = static_cast<long long>(r.get_real("pressure_gradient/vcount").at(0));
  liquid_z_.clear();
  given_liquid_z_ = 0;
  if (r.has("pressure_gradient/liquid_z")) {
    liquid_z_ = r.get_real("pressure_gradient/liquid_z");
    given_liquid_z_ = r.get_real("pressure_gradient/given_liquid_z").at(0);
  }
}

}  // namespace bedshear
