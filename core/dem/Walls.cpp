#include "dem/Walls.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "common/Error.hpp"
#include "dem/ContactEnergy.hpp"
#include "dem/ContactRecords.hpp"
#include "dem/ImpactSpeed.hpp"
#include "dem/RayleighTime.hpp"

namespace bedshear {

SectionSchema Walls::schema() {
  return {"walls",
          "Plane walls at the non-periodic sides of the box and the moving lid (top plane), "
          "Hertz-Mindlin with the grain material's restitution and friction.",
          {choice("convention", {"half_space", "rigid"},
                  "wall stiffness: 'half_space' of the wall material (LIGGGHTS) or 'rigid'")
               .def(std::string("half_space")),
           text("material", "material of the half-space walls; empty: each grain's own")
               .def(std::string("")),
           choice("tensile", {"kept", "clipped"},
                  "end-of-contact attraction kept or clipped (see contacts.tensile)")
               .def(std::string("kept")),
           real("max_impact_speed", "m/s",
                "largest impact speed on a wall expected; sets the refused time-step bound")
               .def(1.0)
               .above(0),
           real("skin", "m",
                "grains closer than this to a wall (beyond contact) are listed as near it; the "
                "lists are rebuilt when a grain has moved half of it")
               .def(2e-4)
               .above(0)},
          {}};
}

Walls::Walls(const Params& p, System& sys)
    : rigid_(p.text("convention") == "rigid"),
      clip_(p.text("tensile") == "clipped"),
      wall_material_(p.text("material")),
      max_impact_speed_(p.real("max_impact_speed")),
      skin_(p.real("skin")) {
  if (!wall_material_.empty() && index_of(sys.materials, wall_material_) < 0)
    throw InputError("walls.material", "no material named '" + wall_material_ + "'",
                     "name one of the scene's materials or leave it empty");
  // Built here, not at setup(): step_limit() is asked before.
  laws_ =
      ContactLawTable::walls(sys.materials, clip_, rigid_,
                             wall_material_.empty() ? -1 : index_of(sys.materials, wall_material_));
}

void Walls::setup(System& sys) {
  planes_.clear();
  axes_.clear();
  for (int a = 0; a < 3; ++a) {
    if (sys.domain.periodic[a]) continue;
    axes_.push_back(a);
    planes_.push_back({a, false, false});
    planes_.push_back({a, true, a == 2 && sys.domain.lid});
  }
  const GrainSet& g = sys.grains;
  material_.resize(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) material_[i] = sys.species[g.species[i]].material;
  const std::size_t slots = g.size() * planes_.size();
  if (loaded_ && (ids_ != g.id || slots_.size() != slots)) loaded_ = false;
  if (!loaded_) {
    started_ = false;
    if (slots_.size() != slots) slots_.assign(slots);
  }
  ids_ = g.id;
  loaded_ = false;
  near_.clear();  // listed again at the next evaluation
}

namespace {

// A plane's listed grains are a sparse, increasing subset of the Morton order (the floor's layer
// comes in runs between the layers above it), which the hardware prefetcher does not follow on a
// bed larger than the cache: what the offer and the evaluation read of a grain is requested this
// many grains ahead. Measured at 100 000 grains, the walls' time a third less; at 1 000, within
// the noise (docs/dem.md, "Cost per grain-step"). A hint only: it changes no result.
constexpr std::size_t kPrefetchAhead = 16;

// Inlined where it is used: a call to a function that only prefetches is one without effects,
// which the optimiser removes.
[[gnu::always_inline]] inline void prefetch_grain(const GrainSet& g, const Vec3* ve, const Vec3* we,
                                                  const ContactSlots& slots, std::size_t i,
                                                  std::size_t slot) {
  __builtin_prefetch(&g.position[i]);
  __builtin_prefetch(&g.radius[i]);
  __builtin_prefetch(&ve[i]);
  __builtin_prefetch(&we[i]);
  __builtin_prefetch(&g.velocity[i]);
  __builtin_prefetch(&g.omega[i]);
  __builtin_prefetch(&g.mass[i]);
  __builtin_prefetch(&slots.touch[slot]);
  __builtin_prefetch(&slots.xi[slot]);
  __builtin_prefetch(&g.force[i], 1);
  __builtin_prefetch(&g.torque[i], 1);
}

}  // namespace

void Walls::add_grain_forces(System& sys) {
  GrainSet& g = sys.grains;
  const std::size_t n = g.size();
  if (n == 0 || planes_.empty()) return;
  if (material_.size() != n || slots_.size() != n * planes_.size()) setup(sys);
  slots_.forces_kept = sys.keep_contact_forces;
  const bool first = !started_;  // as in Contacts::add_grain_forces
  started_ = true;
  ve_ = first ? g.velocity.data() : g.velocity_estimate.data();
  we_ = first ? g.omega.data() : g.omega_estimate.data();
  const Vec3* ve = ve_;
  const double dt = first ? 0.0 : sys.clock.dt;
  const double h = sys.clock.dt;
  // Forces are evaluated at the end of the step being taken (time + dt), except at t = 0.
  const double u_lid = sys.domain.lid_schedule.velocity(sys.clock.time + dt);
  const std::size_t nw = planes_.size();
  sys.wall_load.assign(nw, {});
  if (!batch_) batch_ = std::make_unique<ContactBatch>();
  ContactBatch& b = *batch_;
  b.clear();
  b.set_law(laws_.size() == 1 ? &laws_.coefficients(0) : nullptr);
  // How far the damping window of a contact of a grain reaches: h/2 (|v*| + |v_wall|), bounded
  // here over all grains, and computed below for each grain offered. The same pass tests the
  // lists: a plane's gaps change only along its axis, so only those coordinates are compared
  // with the listing's (one pass, 56 bytes a grain: docs/dem.md, "Cost per grain-step").
  double speed2_max = 0;
  std::size_t far = 0;
  const bool lists_made = near_.size() == nw && at_listing_.size() == n * axes_.size();
  if (lists_made) {
    const double half = 0.5 * skin_;
    const Vec3* x = g.position.data();
    const double* then = at_listing_.data();
    const std::size_t na = axes_.size();
    for (std::size_t i = 0; i < n; ++i) {
      speed2_max = std::max(speed2_max, norm2(ve[i]));
      // Counted without an early exit, as NeighbourList's test.
      for (std::size_t a = 0; a < na; ++a)
        far += std::fabs((&x[i].x)[axes_[a]] - then[i * na + a]) > half;
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) speed2_max = std::max(speed2_max, norm2(ve[i]));
  }
  const double reach_max = 0.5 * h * (std::sqrt(speed2_max) + std::fabs(u_lid));
  u_lid_ = u_lid;
  if (!lists_made || far > 0) list_near(sys);
  // Plane by plane, every grain near it offered without a branch; only those that touch the
  // plane, or whose window may, are kept. A grain not listed is more than half the skin away,
  // so it cannot, unless a window is longer than that: then every grain is offered.
  const bool everyone = reach_max >= 0.5 * skin_;
  for (std::size_t p = 0; p < nw; ++p) {
    const WallPlane& wp = planes_[p];
    const int axis = wp.axis;  // WallPlane::gap, with the plane's constants kept in registers
    const double sign = wp.sign(), origin = wp.origin(sys.domain);
    const std::size_t count = everyone ? n : near_[p].size();
    const std::int32_t* listed = near_[p].data();
    for (std::size_t q = 0; q < count; ++q) {
      const std::size_t i = everyone ? q : static_cast<std::size_t>(listed[q]);
      if (!everyone && q + kPrefetchAhead < count) {
        const auto ahead = static_cast<std::size_t>(listed[q + kPrefetchAhead]);
        prefetch_grain(g, ve, we_, slots_, ahead, ahead * nw + p);
      }
      const double r = g.radius[i];
      const double gap = sign * ((&g.position[i].x)[axis] - origin);
      const std::size_t s = i * nw + p;
      if (2 * slots_.touch[s] + (gap >= r ? 1 : 0) == 3) slots_.forget(s);  // see Contacts
      const double reach = 0.5 * h * (std::sqrt(norm2(ve[i])) + std::fabs(u_lid));
      b.offer_contact(static_cast<std::int32_t>(s), static_cast<std::int32_t>(i), r - gap,
                      gap < r + reach);
      if (b.full()) flush(sys, dt, h);
    }
  }
  flush(sys, dt, h);
}

void Walls::list_near(const System& sys) {
  const GrainSet& g = sys.grains;
  const std::size_t nw = planes_.size();
  near_.assign(nw, {});
  for (std::size_t p = 0; p < nw; ++p) {
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (planes_[p].gap(g.position[i], sys.domain) < g.radius[i] + skin_) {
        near_[p].push_back(static_cast<std::int32_t>(i));
      } else if (slots_.touch[i * nw + p]) {  // apart by more than the skin
        slots_.forget(i * nw + p);
      }
    }
  }
  const std::size_t na = axes_.size();
  at_listing_.resize(g.size() * na);
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t a = 0; a < na; ++a) at_listing_[i * na + a] = (&g.position[i].x)[axes_[a]];
}

void Walls::flush(System& sys, double dt, double h) {
  ContactBatch& b = *batch_;
  GrainSet& g = sys.grains;
  const std::size_t nw = planes_.size();
  for (int m = 0; m < b.size(); ++m) {
    const std::size_t s = static_cast<std::size_t>(b.slot(m));
    const std::int32_t i = b.i(m);
    const WallPlane& wp = planes_[s - static_cast<std::size_t>(i) * nw];
    const Vec3 nrm = wp.normal();
    const Vec3 vw = wp.lid ? Vec3{u_lid_, 0, 0} : Vec3{};
    const double lever = g.radius[i] - 0.5 * b.overlap(m);  // to the middle of the overlap
    const Vec3 v_step = contact_velocity(g.velocity[i], vw, g.omega[i], {}, lever, 0, nrm);
    const Vec3 v_est = contact_velocity(ve_[i], vw, we_[i], {}, lever, 0, nrm);
    b.set_contact(m, {.n = nrm,
                      .li = lever,
                      .v_step = v_step,
                      .v_est = v_est,
                      .r_eff = g.radius[i],
                      .m_eff = g.mass[i],
                      .xi = slots_.xi[s],
                      .law = laws_.size() == 1 ? nullptr : &laws_.coefficients(material_[i])});
  }
  b.evaluate(dt, h);
  const Vec3* we = we_;
  for (int m = 0; m < b.size(); ++m) {
    const std::int32_t i = b.i(m), s = b.slot(m);
    g.force[i] += b.force(m);
    sys.wall_load[static_cast<std::size_t>(s) % nw] -= b.force(m);  // the reaction
    g.torque[i] += b.torque_i(m);
    if (b.touching(m) && b.law(m).mu_roll > 0)
      g.torque[i] += rolling_torque(b.law(m).mu_roll, b.r_eff(m), b.fn(m), we[i]);
    slots_.record(static_cast<std::size_t>(s), b, m);
  }
  if (sys.energy) tally_energy(sys, dt);
  b.clear();
}

void Walls::tally_energy(System& sys, double dt) const {
  const ContactBatch& b = *batch_;
  tally_contact_energy(b, dt, we_, *sys.energy);
  const std::size_t nw = planes_.size();
  for (int m = 0; m < b.size(); ++m)
    if (planes_[static_cast<std::size_t>(b.slot(m)) % nw].lid)
      sys.energy->lid_power += b.force(m).x * u_lid_;
}

void Walls::validate(const System& sys) const {
  const Domain& d = sys.domain;
  if (d.periodic[0] && d.periodic[1] && d.periodic[2])
    return;  // no wall to hit (setup builds them)
  refuse_grains_faster_than(sys.grains, max_impact_speed_, "walls.max_impact_speed");
}

StepLimit Walls::step_limit(const System& sys) const {
  const GrainSet& g = sys.grains;
  if (g.empty() || laws_.empty()) return {};
  std::size_t s = 0;
  for (std::size_t i = 1; i < g.size(); ++i)
    if (g.radius[i] < g.radius[s]) s = i;
  const Material& m = sys.material_of(s);
  const PairLaw& l = laws_.law(sys.species[g.species[s]].material);
  StepLimit lim;
  lim.warn = 0.2 * rayleigh_time(g.radius[s], g.mass[s] / g.volume(s), m);
  lim.refuse = hertz_stable_step(l.E_star, g.radius[s], g.mass[s], l.damp, max_impact_speed_);
  lim.reason = fmt::format(
      "walls: 20 % of the Rayleigh time of the smallest grain (d = {:.3g} mm) is {:.3g} s; the "
      "explicit step is unstable above {:.3g} s for its impact on a wall at {:g} m/s",
      2e3 * g.radius[s], lim.warn, lim.refuse, max_impact_speed_);
  return lim;
}

std::size_t Walls::contact_count() const {
  return slots_.count();
}

void Walls::probe(const System&, std::map<std::string, double>& out) const {
  out["walls/count"] = static_cast<double>(contact_count());
}

void Walls::publish(const System& sys, std::vector<Dataset>& out) const {
  const ContactListDatasets ds = contact_list_datasets(out);
  slots_.require_forces("walls");
  const GrainSet& g = sys.grains;
  const std::size_t nw = planes_.size();
  // By grain id, then wall: the same list whatever order the grains are stored in.
  std::vector<std::pair<std::int64_t, std::size_t>> rows;  // (id, slot)
  for (std::size_t s = 0; s < slots_.size() && s / nw < g.size(); ++s)
    if (slots_.touch[s]) rows.emplace_back(g.id[s / nw], s);
  std::sort(rows.begin(), rows.end());
  for (const auto& [id, s] : rows) {
    const std::size_t i = s / nw, p = s % nw;
    const WallPlane& wp = planes_[p];
    const Vec3 nrm = wp.normal();
    const double gap = wp.gap(g.position[i], sys.domain);
    append_row(*ds.i, static_cast<double>(id));
    append_row(*ds.j, -1.0 - static_cast<double>(p));
    append_row(*ds.point, g.position[i] - 0.5 * (g.radius[i] + gap) * nrm);
    append_row(*ds.normal, slots_.fn[s] * nrm);
    append_row(*ds.tangential, slots_.ft[s]);
  }
}

void Walls::reorder(System& /*sys*/, const Permutation& p) {
  const std::size_t nw = planes_.size();
  permute(material_, p);
  permute(ids_, p);
  permute(slots_.xi, p, nw);
  permute(slots_.ft, p, nw);
  permute(slots_.fn, p, nw);
  permute(slots_.touch, p, nw);
  permute(at_listing_, p, axes_.size());
  // Listed grains in increasing row order, as list_near() gives them.
  for (auto& near : near_) {
    rename_rows(near, p);
    std::sort(near.begin(), near.end());
  }
}

void Walls::save(StateWriter& w) const {
  w.put("walls/ids", ids_);
  save_contact_history(w, "walls/", slots_, started_);
}

void Walls::load(const StateReader& r) {
  ids_ = r.get_int("walls/ids");
  load_contact_history(r, "walls/", slots_, started_);
  loaded_ = true;
}

}  // namespace bedshear
