#pragma once
// What the two contact effects (grain-grain and grain-wall) write: the shared contact-list
// datasets of a snapshot, and their per-slot history (spring, forces, in-contact flag, whether
// the first evaluation is done) in a checkpoint, under the effect's own prefix ("contacts/",
// "walls/").
#include <cstdint>
#include <string>
#include <vector>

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

// The history of one contact effect: read-only to save it, writable to load it.
template <class V, class D, class B, class E>
struct ContactHistory {
  V& xi;
  V& ft;
  D& fn;
  B& touch;
  E& started;  // the first evaluation (at the state's own time, no spring step) is done
};
using ContactHistoryIn = ContactHistory<const std::vector<Vec3>, const std::vector<double>,
                                        const std::vector<std::uint8_t>, const bool>;
using ContactHistoryOut =
    ContactHistory<std::vector<Vec3>, std::vector<double>, std::vector<std::uint8_t>, bool>;

inline void save_contact_history(StateWriter& w, const std::string& prefix,
                                 const ContactHistoryIn& h) {
  w.put(prefix + "xi", flatten(h.xi));
  w.put(prefix + "ft", flatten(h.ft));
  w.put(prefix + "fn", h.fn);
  w.put(prefix + "touch", to_int64(h.touch));
  w.put(prefix + "started", std::vector<std::int64_t>{h.started ? 1 : 0});
}

inline void load_contact_history(const StateReader& r, const std::string& prefix,
                                 const ContactHistoryOut& h) {
  h.xi = unflatten(r.get_real(prefix + "xi"));
  h.ft = unflatten(r.get_real(prefix + "ft"));
  h.fn = r.get_real(prefix + "fn");
  const auto t = r.get_int(prefix + "touch");
  h.touch.assign(t.begin(), t.end());
  h.started = r.get_int(prefix + "started").at(0) != 0;
}

}  // namespace bedshear
