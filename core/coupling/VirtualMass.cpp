#include "coupling/VirtualMass.hpp"

#include <algorithm>

#include "common/Error.hpp"
#include "common/Flatten.hpp"
#include "coupling/CouplingState.hpp"
#include "coupling/FluidSample.hpp"

namespace bedshear {

SectionSchema VirtualMass::schema() {
  return {
      "virtual_mass",
      "Virtual-mass force C rho_f V_p (Du_f/Dt - dv_p/dt), the dv_p/dt part implicit.",
      {real("coefficient", "", "virtual-mass coefficient C (0.5 for a sphere)")
           .def(0.5)
           .range(0, 2),
       boolean("two_way", "false: the liquid does not feel the reaction (for checks)").def(true)},
      {"fluid"}};
}

VirtualMass::VirtualMass(const Params& p, System&)
    : c_(p.real("coefficient")), two_way_(p.boolean("two_way")) {}

void VirtualMass::set_added_mass(System& sys) {
  if (!sys.fluid) return;
  GrainSet& g = sys.grains;
  for (std::size_t i = 0; i < g.size(); ++i)
    g.added_mass[i] = c_ * sys.fluid->density * g.volume(i);
}

void VirtualMass::setup(System& sys) {
  set_added_mass(sys);
}

void VirtualMass::add_exchange(System& sys) {
  set_added_mass(sys);  // also for grains inserted since the last step
  GrainSet& g = sys.grains;
  const std::size_t n = g.size();
  if (vref_.size() != n) {
    dudt_.assign(n, {});
    pending_.assign(n, {});
    held_time_ = 0;
    vref_ = g.velocity;
  }
  if (g.empty()) return;
  const GrainWeights& w = grain_weights(sys);
  const double dt_next = sys.clock.fluid_dt();
  for (std::size_t i = 0; i < n; ++i) {
    if (g.fixed[i]) continue;
    // F_vm impulse of the last interval: m_a (sum dt Du/Dt - change of v).
    pending_[i] += g.added_mass[i] * (held_time_ * dudt_[i] - (g.velocity[i] - vref_[i]));
    vref_[i] = g.velocity[i];
    if (two_way_) w.spread(i, (-1.0 / dt_next) * pending_[i], sys.fluid->explicit_force);
  }
  held_time_ = 0;
}

void VirtualMass::fluid_advanced(System&, double) {
  if (two_way_) std::fill(pending_.begin(), pending_.end(), Vec3{});
}

void VirtualMass::cells_to_grains(System& sys) {
  sample_at_grains(sys, &FluidField::dudt, dudt_);
}

void VirtualMass::hold_grain_forces(System& sys) {
  GrainSet& g = sys.grains;
  if (dudt_.size() != g.size()) return;
  for (std::size_t i = 0; i < g.size(); ++i) g.held_force[i] += g.added_mass[i] * dudt_[i];
}

void VirtualMass::add_grain_forces(System& sys) {
  if (dudt_.size() != sys.grains.size()) return;
  held_time_ += eval_weight_ * sys.clock.dt;
  eval_weight_ = 1.0;
}

void VirtualMass::complete_grain_force(const System& sys, std::vector<Vec3>& f) const {
  // The implicit part -m_a dv_p/dt, with dv_p/dt = F / (m + m_a) from the total applied force F.
  const GrainSet& g = sys.grains;
  for (std::size_t i = 0; i < f.size() && i < g.size(); ++i)
    if (g.fixed[i] == GrainSet::kFree)
      f[i] -= (g.added_mass[i] / (g.mass[i] + g.added_mass[i])) * g.force[i];
}

Vec3 VirtualMass::pending_impulse(const System& sys, const std::vector<Vec3>& v) const {
  Vec3 s;
  const GrainSet& g = sys.grains;
  for (std::size_t i = 0; i < vref_.size() && i < g.size(); ++i)
    if (!g.fixed[i])
      s += pending_[i] + g.added_mass[i] * (held_time_ * dudt_[i] - (v[i] - vref_[i]));
  return s;
}

void VirtualMass::save(StateWriter& w) const {
  w.put("virtual_mass/vref", flatten(vref_));
  w.put("virtual_mass/held_time", std::vector<double>{held_time_});
  w.put("virtual_mass/pending", flatten(pending_));
  w.put("virtual_mass/dudt", flatten(dudt_));
  w.put("virtual_mass/eval_weight", std::vector<double>{eval_weight_});
}

void VirtualMass::load(const StateReader& r) {
  if (!r.has("virtual_mass/vref")) return;
  // Checked before anything is restored: a refused checkpoint leaves the effect as it was.
  if (!r.has("virtual_mass/held_time"))
    throw InputError("virtual_mass", "the checkpoint has no virtual_mass/held_time",
                     "restart from a checkpoint written by this version of bedshear, or rerun");
  vref_ = unflatten(r.get_real("virtual_mass/vref"));
  held_time_ = r.get_real("virtual_mass/held_time").at(0);
  pending_ = unflatten(r.get_real("virtual_mass/pending"));
  dudt_ = unflatten(r.get_real("virtual_mass/dudt"));
  // A restart evaluates no forces before its first step: the weight goes on as it was.
  eval_weight_ = r.get_real("virtual_mass/eval_weight").at(0);
  const std::size_t n = vref_.size();
  if (pending_.size() != n || dudt_.size() != n)
    throw InputError("virtual_mass", "the saved virtual-mass arrays differ in length",
                     "restart from a checkpoint written by a run of this scene");
}

void VirtualMass::reorder(System& /*sys*/, const Permutation& p) {
  permute(dudt_, p);
  permute(vref_, p);
  permute(pending_, p);
}

}  // namespace bedshear
