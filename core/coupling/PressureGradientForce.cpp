#include "coupling/PressureGradientForce.hpp"

#include "common/Error.hpp"
#include "coupling/CouplingState.hpp"
#include "coupling/FluidSample.hpp"

namespace bedshear {

SectionSchema PressureGradientForce::schema() {
  return {"pressure_gradient",
          "Pressure-gradient force -V_p grad p on the grains (includes buoyancy).",
          {},
          {"fluid"}};
}

PressureGradientForce::PressureGradientForce(const Params&, System& sys) {
  coupling_state(sys).return_flow_pressure = true;
}

namespace {
const ReturnFlow* return_flow(const System& sys) {
  return sys.coupling ? sys.coupling->return_flow.get() : nullptr;
}
}  // namespace

void PressureGradientForce::add_exchange(System& sys) {
  FluidField& f = *sys.fluid;
  const double dt = sys.clock.fluid_dt();
  const ReturnFlow* rf = return_flow(sys);
  if (!rf) return;
  // Along z the walls hold the whole return-flow answer the grains took at once, its drag as its
  // pressure. The drag's ledger hands the liquid the reaction of that drag (so the drag exchange
  // stays exact); here the liquid gets it back, where the grains are. Otherwise the liquid, held
  // by continuity in a packed bed, turns that reaction into pressure a fluid step late and the
  // grains feel the answer twice: a lagged gain that grew a settled bed's rattling under
  // backward Euler (docs/coupling.md).
  if (rf->liquid_z.size() == sys.grains.size() && !rf->liquid_z.empty()) {
    const GrainWeights& w = grain_weights(sys);
    for (std::size_t i = 0; i < rf->liquid_z.size(); ++i)
      if (rf->liquid_z[i] != 0) w.spread_component(i, rf->liquid_z[i] / dt, f.explicit_force, 2);
  }
  // Along the periodic directions the pressure's force sums to zero over the box, so the return
  // flow's answer given to the grains since the last fluid step goes to the liquid over this
  // step, spread by liquid volume (as a uniform mean pressure gradient would push it). Along z
  // the walls carry the pressure's momentum: given to the liquid there as a reaction it would
  // raise a hydrostatic pressure that pushes the grains again, and that feedback grows
  // (measured).
  if (rf->impulse == Vec3{}) return;
  const std::vector<double>& vol = cell_volumes(sys);
  double liquid = 0;
  for (std::size_t c = 0; c < vol.size(); ++c) liquid += f.alpha[c] * vol[c];
  Vec3 density = (-1.0 / (dt * liquid)) * rf->impulse;
  density.z = 0;
  for (std::size_t c = 0; c < vol.size(); ++c) f.explicit_force[c] += f.alpha[c] * density;
}

void PressureGradientForce::fluid_advanced(System& sys, double) {
  const ReturnFlow* rf = return_flow(sys);
  if (!rf) return;
  given_z_ += rf->impulse.z;
  for (double j : rf->liquid_z) given_liquid_z_ += j;
}

Vec3 PressureGradientForce::pending_impulse(const System& sys) const {
  const ReturnFlow* rf = return_flow(sys);
  return rf ? rf->pending_impulse() : Vec3{};
}

void PressureGradientForce::probe(const System& sys, std::map<std::string, double>& out) const {
  // What the liquid was given over the finished fluid steps, and the interval's so far.
  const ReturnFlow* rf = return_flow(sys);
  out["pressure_gradient/return_impulse_z"] = given_z_ + (rf ? rf->pending_impulse().z : 0.0);
  out["pressure_gradient/liquid_impulse_z"] = given_liquid_z_ + (rf ? rf->pending_liquid_z() : 0.0);
}

void PressureGradientForce::cells_to_grains(System& sys) {
  sample_at_grains(sys, &FluidField::grad_p, grad_p_);
}

void PressureGradientForce::hold_grain_forces(System& sys) {
  GrainSet& g = sys.grains;
  if (grad_p_.size() != g.size()) return;
  for (std::size_t i = 0; i < g.size(); ++i) g.held_force[i] -= g.volume(i) * grad_p_[i];
}

void PressureGradientForce::complete_grain_force(const System& sys, std::vector<Vec3>& f) const {
  const ReturnFlow* rf = return_flow(sys);
  if (!rf || !rf->answered) return;
  for (std::size_t i = 0; i < f.size(); ++i) f[i] -= rf->pressure_force(i);
}

void PressureGradientForce::reorder(System& /*sys*/, const Permutation& p) {
  permute(grad_p_, p);
}

void PressureGradientForce::save(StateWriter& w) const {
  w.put("pressure_gradient/given_z", std::vector<double>{given_z_});
  w.put("pressure_gradient/given_liquid_z", std::vector<double>{given_liquid_z_});
}

void PressureGradientForce::load(const StateReader& r) {
  if (!r.has("pressure_gradient/given_z")) return;
  given_z_ = r.get_real("pressure_gradient/given_z").at(0);
  given_liquid_z_ = r.has("pressure_gradient/given_liquid_z")
                        ? r.get_real("pressure_gradient/given_liquid_z").at(0)
                        : 0.0;
}

}  // namespace bedshear
