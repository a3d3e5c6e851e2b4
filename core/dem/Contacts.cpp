#include "dem/Contacts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/Error.hpp"
#include "dem/ContactEnergy.hpp"
#include "dem/ContactRecords.hpp"
#include "dem/ImpactSpeed.hpp"
#include "dem/RayleighTime.hpp"
#include "dem/SpatialOrder.hpp"

namespace bedshear {

SectionSchema Contacts::schema() {
  return {"contacts",
          "Grain-grain Hertz-Mindlin contacts with tangential history, Coulomb friction, "
          "rolling resistance (materials' rolling_friction) and damping from the restitution.",
          {choice("tensile", {"kept", "clipped"},
                  "end-of-contact attraction of the damped normal force: 'kept' (LIGGGHTS "
                  "limitForce off; e exact) or 'clipped' at zero (damping calibrated so that e "
                  "is still the requested one)")
               .def(std::string("kept")),
           real("skin", "m", "Verlet skin of the neighbour list").def(2e-4).above(0),
           real("max_impact_speed", "m/s",
                "largest relative impact speed expected; sets the refused time-step bound")
               .def(1.0)
               .above(0)},
          {}};
}

Contacts::Contacts(const Params& p, System& sys)
    : clip_(p.text("tensile") == "clipped"),
      skin_(p.real("skin")),
      max_impact_speed_(p.real("max_impact_speed")),
      n_materials_(static_cast<int>(sys.materials.size())),
      laws_(ContactLawTable::grain_pairs(sys.materials, clip_)),
      rolling_(laws_.any_rolling()) {}

void Contacts::setup(System& sys) {
  const GrainSet& g = sys.grains;
  material_.resize(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) material_[i] = sys.species[g.species[i]].material;
  if (loaded_ && ids_at_build_ != g.id) {
    // The grains are not those of the checkpoint (order or count changed): keep the history by
    // grain ids, rebuild the list, and accept that this restart is not bit-for-bit.
    if (list_) {
      const auto& rs = list_->row_start();
      const auto& nb = list_->nbr();
      for (std::size_t i = 0; i + 1 < rs.size(); ++i)
        for (int k = rs[i]; k < rs[i + 1]; ++k)
          if (slots_.touch[k]) pending_[{ids_at_build_[i], ids_at_build_[nb[k]]}] = slots_.xi[k];
    }
    list_.reset();
    loaded_ = false;
  }
  if (!loaded_) started_ = false;
  loaded_ = false;
}

void Contacts::rebuild(const System& sys) {
  const GrainSet& g = sys.grains;
  const std::size_t n = g.size();
  std::vector<std::int32_t> old_rs, old_nb;
  std::vector<Vec3> old_xi;
  const bool have_old = list_->pairs() > 0 || list_->builds() > 0;
  if (have_old) {
    old_rs = list_->row_start();
    old_nb = list_->nbr();
    old_xi.swap(slots_.xi);
  }
  const bool same_grains = have_old && ids_at_build_ == g.id;
  if (have_old && !same_grains) {
    for (std::size_t i = 0; i + 1 < old_rs.size(); ++i)
      for (int k = old_rs[i]; k < old_rs[i + 1]; ++k)
        if (norm2(old_xi[k]) > 0)
          pending_[{ids_at_build_[i], ids_at_build_[old_nb[k]]}] = old_xi[k];
  }
  list_->build(g, sys.domain);
  row_of_.clear();
  const auto& rs = list_->row_start();
  const auto& nb = list_->nbr();
  const std::size_t m = nb.size();
  slots_.assign(m);
  if (same_grains) {
    // Rows are sorted by j: merge old and new rows.
    for (std::size_t i = 0; i < n; ++i) {
      int a = old_rs[i];
      const int a_end = old_rs[i + 1];
      for (int k = rs[i]; k < rs[i + 1] && a < a_end; ++k) {
        while (a < a_end && old_nb[a] < nb[k]) ++a;
        if (a < a_end && old_nb[a] == nb[k]) {
          slots_.xi[k] = old_xi[a];
          slots_.touch[k] = 1;  // so that the spring is reset if the pair has just separated
        }
      }
    }
  } else if (!pending_.empty()) {
    for (std::size_t i = 0; i < n; ++i)
      for (int k = rs[i]; k < rs[i + 1]; ++k) {
        const std::int64_t a = g.id[i], b = g.id[nb[k]];
        if (auto it = pending_.find({a, b}); it != pending_.end()) {
          slots_.xi[k] = it->second;
          slots_.touch[k] = 1;
        } else if (auto jt = pending_.find({b, a}); jt != pending_.end()) {
          slots_.xi[k] = -jt->second;
          slots_.touch[k] = 1;
        }
      }
    pending_.clear();
  }
  ids_at_build_ = g.id;
  order_due_ = true;
}

Permutation Contacts::wanted_order(const System& sys) {
  if (!order_due_) return {};
  order_due_ = false;
  double r_max = 0;
  for (double r : sys.grains.radius) r_max = std::max(r_max, r);
  return spatial_order(sys.grains, sys.domain, 2 * r_max + skin_);
}

void Contacts::reorder(System& /*sys*/, const Permutation& p) {
  permute(material_, p);
  if (list_ && ids_at_build_.size() == p.size() && list_->row_start().size() == p.size() + 1) {
    std::vector<std::int32_t> from, flipped;
    list_->permute(p, from, flipped);
    ContactSlots old = std::move(slots_);
    slots_.assign(from.size());
    for (std::size_t k = 0; k < from.size(); ++k) {
      const std::size_t o = static_cast<std::size_t>(from[k]);
      const double sign = flipped[k] ? -1.0 : 1.0;  // seen from the other grain
      slots_.xi[k] = sign * old.xi[o];
      slots_.ft[k] = sign * old.ft[o];
      slots_.fn[k] = old.fn[o];
      slots_.touch[k] = old.touch[o];
    }
    row_of_.clear();  // described again for the new rows
  }
  permute(ids_at_build_, p);
}

void Contacts::add_grain_forces(System& sys) {
  GrainSet& g = sys.grains;
  const std::size_t n = g.size();
  if (n < 2) return;  // one grain: no neighbour search is ever built
  if (material_.size() != n) setup(sys);
  slots_.forces_kept = sys.keep_contact_forces;
  // The first evaluation is at the state's own time: v* = v, and the spring does not advance.
  const bool first = !started_;
  started_ = true;
  ve_ = first ? g.velocity.data() : g.velocity_estimate.data();
  we_ = first ? g.omega.data() : g.omega_estimate.data();
  const double dt = first ? 0.0 : sys.clock.dt;
  const double h = sys.clock.dt;

  // How far each grain's damping window reaches, h/2 |v*|, and the list's rebuild test
  // (NeighbourList::needs_rebuild) in one pass over the grains: docs/dem.md, "Cost per
  // grain-step".
  const PeriodicImage image(sys.domain);
  reach_.resize(n);
  const Vec3* ve = ve_;
  const Vec3* x = g.position.data();
  bool due = !list_ || list_->built_positions().size() != n;
  if (!due) {
    const Vec3* then = list_->built_positions().data();
    const double half = 0.5 * list_->skin(), lim = half * half;
    std::size_t far = 0;  // counted without an early exit, as moved_more_than()
    for (std::size_t i = 0; i < n; ++i) {
      reach_[i] = 0.5 * h * std::sqrt(norm2(ve[i]));
      far += norm2(image(x[i], then[i])) > lim;
    }
    due = far > 0;
  } else {
    for (std::size_t i = 0; i < n; ++i) reach_[i] = 0.5 * h * std::sqrt(norm2(ve[i]));
  }
  if (!list_) list_ = std::make_unique<NeighbourList>(skin_);
  if (due) rebuild(sys);
  if (!batch_) batch_ = std::make_unique<ContactBatch>();

  // Three passes over batches of pairs: pick the pairs that touch, or whose damping window may
  // (closer than h/2 |v*_i - v*_j|, bounded by the grains' speeds), without a branch; collect
  // their geometry and velocities; evaluate the law over the batch and add the forces in pair
  // order.
  const std::int32_t* nb = list_->nbr().data();
  const double* rad = g.radius.data();
  const double* reach = reach_.data();
  ContactBatch& b = *batch_;
  b.clear();
  b.set_law(n_materials_ == 1 ? &laws_.coefficients(0) : nullptr);
  // One flat loop over the pairs (the row of each from row_of_), without data-dependent
  // branches (docs/dem.md, "Performance").
  if (row_of_.size() != list_->pairs()) describe_rows();
  const std::int32_t* row = row_of_.data();
  const std::size_t pairs = list_->pairs();
  // The inner loop offers no more pairs than the batch has room for, so that it has no call. A
  // box periodic along x alone has its own copy.
  auto offer_all = [&](const auto& separation) {
    for (std::size_t k = 0; k < pairs;) {
      const std::size_t end =
          std::min(pairs, k + static_cast<std::size_t>(ContactBatch::capacity - b.size()));
      for (; k < end; ++k) {
        const std::int32_t i = row[k], j = nb[k];
        const Vec3 d = separation(x[i], x[j]);
        const double rsum = rad[i] + rad[j], far = rsum + (reach[i] + reach[j]);
        const double dist2 = norm2(d);
        // Just separated: the spring is forgotten. One test of a combined state, not two branches.
        if (2 * slots_.touch[k] + (dist2 >= rsum * rsum ? 1 : 0) == 3) slots_.forget(k);
        b.offer_pair(static_cast<std::int32_t>(k), i, j, d, dist2 < far * far);
      }
      if (b.full()) evaluate_batch(sys, dt, h);
    }
  };
  if (image.x_only())
    offer_all(PeriodicX(image));
  else
    offer_all(image);
  evaluate_batch(sys, dt, h);
}

void Contacts::describe_rows() {
  const std::int32_t* rs = list_->row_start().data();
  row_of_.resize(list_->pairs());
  for (std::size_t i = 0; i + 1 < list_->row_start().size(); ++i)
    for (int k = rs[i]; k < rs[i + 1]; ++k) row_of_[k] = static_cast<std::int32_t>(i);
}

void Contacts::evaluate_batch(System& sys, double dt, double h) {
  GrainSet& g = sys.grains;
  const Vec3* v = g.velocity.data();
  const Vec3* w = g.omega.data();
  const Vec3* ve = ve_;
  const Vec3* we = we_;
  const double* rad = g.radius.data();
  const double* mass = g.mass.data();
  const int* mat = material_.data();
  ContactBatch& b = *batch_;
  for (int m = 0; m < b.size(); ++m) {
    const std::int32_t i = b.i(m), j = b.j(m), k = b.slot(m);
    // R* and m* from the grains, whose data the pair reads anyway, rather than stored per pair
    // (16 bytes a pair streamed from memory on a large bed: docs/dem.md, "Cost per grain-step").
    const double ri = rad[i], rj = rad[j], mi = mass[i], mj = mass[j];
    b.set_pair(m, {.ri = ri,
                   .rj = rj,
                   .r_eff = ri * rj / (ri + rj),
                   .m_eff = mi * mj / (mi + mj),
                   .dv = v[i] - v[j],
                   .dv_est = ve[i] - ve[j],
                   .wi = w[i],
                   .wj = w[j],
                   .wi_est = we[i],
                   .wj_est = we[j],
                   .xi = slots_.xi[k],
                   .law = n_materials_ == 1 ? nullptr
                                            : &laws_.coefficients(mat[i] * n_materials_ + mat[j])});
  }
  b.evaluate(dt, h);

  Vec3* force = g.force.data();
  Vec3* torque = g.torque.data();
  for (int m = 0; m < b.size(); ++m) {
    const std::int32_t i = b.i(m), j = b.j(m), k = b.slot(m);
    const Vec3 f = b.force(m);
    force[i] += f;
    force[j] -= f;
    torque[i] += b.torque_i(m);
    torque[j] += b.torque_j(m);
    if (rolling_ && b.touching(m)) {
      const Vec3 tr = rolling_torque(b.law(m).mu_roll, b.r_eff(m), b.fn(m), we[i] - we[j]);
      torque[i] += tr;
      torque[j] -= tr;
    }
    slots_.record(k, b, m);
  }
  if (sys.energy) tally_contact_energy(b, dt, we, *sys.energy);
  b.clear();
}

StepLimit Contacts::step_limit(const System& sys) const {
  const GrainSet& g = sys.grains;
  if (g.size() < 2) return {};
  std::size_t s = 0;
  for (std::size_t i = 1; i < g.size(); ++i)
    if (g.radius[i] < g.radius[s]) s = i;
  const Material& m = sys.material_of(s);
  StepLimit l;
  l.warn = 0.2 * rayleigh_time(g.radius[s], g.mass[s] / g.volume(s), m);
  const int k = sys.species[g.species[s]].material;
  const PairLaw& law = this->law(k, k);
  l.refuse = hertz_stable_step(law.E_star, 0.5 * g.radius[s], 0.5 * g.mass[s], law.damp,
                               max_impact_speed_);
  l.reason = fmt::format(
      "contacts: 20 % of the Rayleigh time of the smallest grain (d = {:.3g} mm) is {:.3g} s; "
      "the explicit step is unstable above {:.3g} s for a head-on impact of two such grains at "
      "{:g} m/s (max_impact_speed)",
      2e3 * g.radius[s], l.warn, l.refuse, max_impact_speed_);
  return l;
}

void Contacts::validate(const System& sys) const {
  refuse_grains_faster_than(sys.grains, max_impact_speed_, "contacts.max_impact_speed");
}

std::size_t Contacts::contact_count() const {
  return slots_.count();
}

void Contacts::probe(const System& sys, std::map<std::string, double>& out) const {
  const double c = static_cast<double>(contact_count());
  out["contacts/count"] = c;
  const std::size_t n = sys.grains.size();
  out["contacts/coordination"] = n ? 2 * c / static_cast<double>(n) : 0.0;
  out["contacts/neighbour_builds"] = list_ ? static_cast<double>(list_->builds()) : 0.0;
}

void Contacts::publish(const System& sys, std::vector<Dataset>& out) const {
  const ContactListDatasets ds = contact_list_datasets(out);
  if (!list_) return;
  slots_.require_forces("contacts");
  const GrainSet& g = sys.grains;
  const PeriodicImage image(sys.domain);
  const auto& rs = list_->row_start();
  const auto& nb = list_->nbr();
  // Each contact as (a, b): a the grain of larger id, rows sorted by (id a, id b), so that the
  // list is the same whatever order the grains are stored in.
  struct Row {
    std::int64_t ia, ib;
    std::int32_t a, b, slot;
    double sign;  // +1 when a is the slot's row grain (the slot's tangential force is on it)
  };
  std::vector<Row> rows;
  for (std::size_t i = 0; i + 1 < rs.size() && i < g.size(); ++i)
    for (int k = rs[i]; k < rs[i + 1]; ++k) {
      if (!slots_.touch[k]) continue;
      std::int32_t a = static_cast<std::int32_t>(i), b = nb[k];
      const bool swapped = g.id[a] < g.id[b];
      if (swapped) std::swap(a, b);
      rows.push_back({g.id[a], g.id[b], a, b, k, swapped ? -1.0 : 1.0});
    }
  std::sort(rows.begin(), rows.end(),
            [](const Row& x, const Row& y) { return x.ia != y.ia ? x.ia < y.ia : x.ib < y.ib; });
  for (const Row& r : rows) {
    const Vec3 d = image(g.position[r.a], g.position[r.b]);
    const double dist = norm(d);
    const Vec3 nrm = (1.0 / dist) * d;
    const double overlap = g.radius[r.a] + g.radius[r.b] - dist;
    append_row(*ds.i, static_cast<double>(r.ia));
    append_row(*ds.j, static_cast<double>(r.ib));
    append_row(*ds.point, sys.domain.wrap(g.position[r.a] - (g.radius[r.a] - 0.5 * overlap) * nrm));
    append_row(*ds.normal, slots_.fn[r.slot] * nrm);
    append_row(*ds.tangential, r.sign * slots_.ft[r.slot]);
  }
}

void Contacts::save(StateWriter& w) const {
  w.put("contacts/ids_at_build", ids_at_build_);
  w.put("contacts/has_list", std::vector<std::int64_t>{list_ ? 1 : 0});
  if (list_) {
    w.put("contacts/list_row_start", to_int64(list_->row_start()));
    w.put("contacts/list_nbr", to_int64(list_->nbr()));
    w.put("contacts/list_x_built", flatten(list_->built_positions()));
    w.put("contacts/list_builds", std::vector<std::int64_t>{list_->builds()});
  }
  save_contact_history(w, "contacts/", slots_, started_);
}

void Contacts::load(const StateReader& r) {
  ids_at_build_ = r.get_int("contacts/ids_at_build");
  if (r.get_int("contacts/has_list").at(0)) {
    auto to32 = [](const std::vector<std::int64_t>& v) {
      return std::vector<std::int32_t>(v.begin(), v.end());
    };
    list_ = std::make_unique<NeighbourList>(skin_);
    list_->restore(to32(r.get_int("contacts/list_row_start")), to32(r.get_int("contacts/list_nbr")),
                   unflatten(r.get_real("contacts/list_x_built")),
                   r.get_int("contacts/list_builds").at(0));
  } else {
    list_.reset();
  }
  load_contact_history(r, "contacts/", slots_, started_);
  if (list_ &&
      (slots_.size() != list_->pairs() || ids_at_build_.size() != list_->built_positions().size()))
    throw InputError("contacts/ids_at_build", "the saved contacts do not match the saved list",
                     "restart from a checkpoint written by a run of this scene");
  row_of_.clear();
  loaded_ = true;
}

}  // namespace bedshear
