#include "probes/Energy.hpp"

#include <memory>

#include "common/Error.hpp"

namespace bedshear {

SectionSchema Energy::schema() {
  return {"energy",
          "Time series of the grains' energy budget, J: energy/kinetic (= kinetic_translational "
          "+ kinetic_rotational), energy/elastic (= elastic_normal + elastic_tangential, stored "
          "in the contacts, walls included), energy/dissipated (= dissipated_damping + "
          "dissipated_friction + dissipated_spring_step + dissipated_rolling, accumulated by the "
          "contacts), the work done on the grains energy/work_gravity, work_lid, work_liquid "
          "(every other force) and work_held (holding held and prescribed grains), "
          "energy/stiffening (what the tangential springs gain as their stiffness follows the "
          "overlap) and energy/balance = kinetic + elastic + dissipated - the four works - "
          "stiffening, constant up to the integrator's error.",
          {},
          {}};
}

Energy::Energy(const Params&, System& sys) {
  sys.energy = std::make_unique<EnergyTally>();
}

void Energy::setup(System& sys) {
  x_prev_ = sys.grains.position;
}

void Energy::grain_forces_added(System& sys) {
  EnergyTally& t = *sys.energy;
  const GrainSet& g = sys.grains;
  if (x_prev_.size() != g.size()) x_prev_ = g.position;
  // The work of every force at the velocities the damping used; the grain's own mass takes
  // m / (m + m_added) of the force, the rest is the virtual mass's implicit part (the liquid's).
  double own = 0, fixed = 0, gravity = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double p = dot(g.force[i], g.velocity_estimate[i]);
    const double q = dot(g.torque[i], g.omega_estimate[i]);
    if (g.fixed[i] != GrainSet::kFree)
      fixed += p + q;
    else
      own += g.mass[i] / (g.mass[i] + g.added_mass[i]) * p + q;
    gravity += g.mass[i] * dot(sys.gravity, g.velocity_estimate[i]);
    work_gravity_ += g.mass[i] * dot(sys.gravity, sys.domain.separation(g.position[i], x_prev_[i]));
  }
  x_prev_ = g.position;
  latest_ = {.damping = t.damping,
             .rolling = t.rolling,
             .lid = t.lid_power,
             .liquid = own + fixed - t.contact_power - t.lid_power - gravity,
             .held = -fixed};
  const double w = first_weight_ * sys.clock.dt;
  total_.damping += w * latest_.damping;
  total_.rolling += w * latest_.rolling;
  total_.lid += w * latest_.lid;
  total_.liquid += w * latest_.liquid;
  total_.held += w * latest_.held;
  friction_ += t.friction;
  stiffening_ += t.stiffening;
  spring_step_ += t.spring_step;
  elastic_normal_ = t.elastic_normal;
  elastic_tangential_ = t.elastic_tangential;
  t = {};
  first_weight_ = 1.0;
}

void Energy::probe(const System& sys, std::map<std::string, double>& out) const {
  const GrainSet& g = sys.grains;
  double kt = 0, kr = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g.fixed[i] == GrainSet::kHeld) continue;
    kt += 0.5 * g.mass[i] * norm2(g.velocity[i]);
    kr += 0.5 * g.inertia[i] * norm2(g.omega[i]);
  }
  // The latest evaluation's second half-kick is not applied yet: it counts half.
  const double h = 0.5 * sys.clock.dt;
  const double damping = total_.damping - h * latest_.damping;
  const double rolling = total_.rolling - h * latest_.rolling;
  const double lid = total_.lid - h * latest_.lid, liquid = total_.liquid - h * latest_.liquid;
  const double held = total_.held - h * latest_.held;
  const double elastic = elastic_normal_ + elastic_tangential_;
  const double dissipated = damping + friction_ + spring_step_ + rolling;
  out["energy/kinetic_translational"] = kt;
  out["energy/kinetic_rotational"] = kr;
  out["energy/kinetic"] = kt + kr;
  out["energy/elastic_normal"] = elastic_normal_;
  out["energy/elastic_tangential"] = elastic_tangential_;
  out["energy/elastic"] = elastic;
  out["energy/dissipated_damping"] = damping;
  out["energy/dissipated_friction"] = friction_;
  out["energy/dissipated_spring_step"] = spring_step_;
  out["energy/dissipated_rolling"] = rolling;
  out["energy/dissipated"] = dissipated;
  out["energy/work_gravity"] = work_gravity_;
  out["energy/work_lid"] = lid;
  out["energy/work_liquid"] = liquid;
  out["energy/work_held"] = held;
  out["energy/stiffening"] = stiffening_;
  out["energy/balance"] =
      kt + kr + elastic + dissipated - work_gravity_ - lid - liquid - held - stiffening_;
}

void Energy::save(StateWriter& w) const {
  w.put("energy/latest", std::vector<double>{latest_.damping, latest_.rolling, latest_.lid,
                                             latest_.liquid, latest_.held});
  w.put("energy/total",
        std::vector<double>{total_.damping, total_.rolling, total_.lid, total_.liquid, total_.held,
                            friction_, work_gravity_, elastic_normal_, elastic_tangential_,
                            stiffening_, spring_step_});
}

void Energy::load(const StateReader& r) {
  const auto l = r.get_real("energy/latest"), s = r.get_real("energy/total");
  if (l.size() != 5 || s.size() != 11)
    throw InputError("energy/latest, energy/total", "the saved energy ledgers differ in length",
                     "restart from a checkpoint written by a run of this scene");
  latest_ = {l.at(0), l.at(1), l.at(2), l.at(3), l.at(4)};
  total_ = {s.at(0), s.at(1), s.at(2), s.at(3), s.at(4)};
  friction_ = s.at(5);
  work_gravity_ = s.at(6);
  elastic_normal_ = s.at(7);
  elastic_tangential_ = s.at(8);
  stiffening_ = s.at(9);
  spring_step_ = s.at(10);
  first_weight_ = 1.0;  // the restored evaluation's first half is in the saved totals
}

void Energy::reorder(System& /*sys*/, const Permutation& p) {
  permute(x_prev_, p);
}

}  // namespace bedshear
