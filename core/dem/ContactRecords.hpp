#pragma once
// What the two contact effects (grain-grain and grain-wall) write: the shared contact-list
// datasets of a snapshot, and their per-slot history (spring, forces, in-contact flag, whether
// the first evaluation is done) in a checkpoint, under the effect's own prefix ("contacts/",
// "walls/").
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "common/Error.hpp"
#include "dem/ContactBatch.hpp"
#include "dem/StateArrays.hpp"

namespace bedshear {

struct ContactListDatasets {
  Dataset *i, *j, *point, *normal, *tangential;
};

// The five contact-list datasets in `out`, created if absent (the other effect may have).
inline ContactListDatasets contact_list_datasets(std::vector<Dataset>& out) {
  out.reserve(out.size() + 5);  // the five pointers below must survive the push_backs
  return {&dataset(out, "contacts/i", "-", 1, "grain id of the first grain"),
          &dataset(out, "contacts/j", "-", 1,
                   "grain id of the second grain; -1 - wall index for a wall"),
          &dataset(out, "contacts/point", "m", 3, "contact point (middle of the overlap)"),
          &dataset(out, "contacts/force_normal", "N", 3, "normal force on grain i"),
          &dataset(out, "contacts/force_tangential", "N", 3, "tangential force on grain i")};
}

// The history of one contact effect, per slot (a neighbour-list pair, or a grain and a wall).
struct ContactSlots {
  std::vector<Vec3> xi;    // tangential spring
  std::vector<Vec3> ft;    // last tangential force on grain i
  std::vector<double> fn;  // last normal force (signed, > 0 repulsive)
  // 1: in contact at the last evaluation. Not a char type (aliasing: docs/dem.md, "Performance").
  std::vector<std::int32_t> touch;
  // Whether the last evaluation wrote ft and fn (System::keep_contact_forces): an evaluation
  // whose state nothing reads leaves them as the last one that kept them, 32 bytes a contact
  // fewer to write (docs/dem.md, "Contact forces kept for the steps that are read").
  bool forces_kept = true;

  void assign(std::size_t n) {
    xi.assign(n, {});
    ft.assign(n, {});
    fn.assign(n, 0.0);
    touch.assign(n, 0);
  }
  std::size_t size() const { return touch.size(); }
  // The pair has separated: its spring is forgotten.
  void forget(std::size_t k) {
    touch[k] = 0;
    xi[k] = {};
  }
  // Contact m of an evaluated batch, for slot k.
  void record(std::size_t k, const ContactBatch& b, int m) {
    xi[k] = b.xi(m);
    touch[k] = b.touching(m) ? 1 : 0;
    if (!forces_kept) return;
    fn[k] = b.fn(m);
    ft[k] = b.ft(m);
  }
  // Before fn and ft are read: the last evaluation must have written them.
  void require_forces(const std::string& effect) const {
    if (!forces_kept)
      throw Error(effect +
                  ": the contact forces of the last step were not kept (Simulation::step(false)); "
                  "take the step before a snapshot with keep_contact_forces = true");
  }
  std::size_t count() const {
    return static_cast<std::size_t>(std::count(touch.begin(), touch.end(), std::int32_t{1}));
  }
};

// `started`: the first evaluation (at the state's own time, no spring step) is done.
inline void save_contact_history(StateWriter& w, const std::string& prefix, const ContactSlots& h,
                                 bool started) {
  w.put(prefix + "xi", flatten(h.xi));
  w.put(prefix + "ft", flatten(h.ft));
  w.put(prefix + "fn", h.fn);
  w.put(prefix + "touch", to_int64(h.touch));
  w.put(prefix + "forces_kept", std::vector<std::int64_t>{h.forces_kept ? 1 : 0});
  w.put(prefix + "started", std::vector<std::int64_t>{started ? 1 : 0});
}

inline void load_contact_history(const StateReader& r, const std::string& prefix, ContactSlots& h,
                                 bool& started) {
  h.xi = unflatten(r.get_real(prefix + "xi"));
  h.ft = unflatten(r.get_real(prefix + "ft"));
  h.fn = r.get_real(prefix + "fn");
  const auto t = r.get_int(prefix + "touch");
  h.touch.assign(t.begin(), t.end());
  // Written since the forces may be left unkept; every checkpoint before kept them.
  h.forces_kept = !r.has(prefix + "forces_kept") || r.get_int(prefix + "forces_kept").at(0) != 0;
  started = r.get_int(prefix + "started").at(0) != 0;
  if (h.xi.size() != h.size() || h.ft.size() != h.size() || h.fn.size() != h.size())
    throw InputError(prefix + "xi, ft, fn, touch", "the saved contact history differs in length",
                     "restart from a checkpoint written by a run of this scene");
}

}  // namespace bedshear
