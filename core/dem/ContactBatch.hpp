#pragma once
// Many Hertz-Mindlin contacts evaluated at once, one array per quantity, for speed (why and how:
// docs/dem.md, "Performance"). The caller collects the contacts of many neighbour pairs;
// evaluate() runs the law over all of them in branch-free loops, and the few contacts the loops
// cannot finish exactly (start and end of a contact, a frame that turned far, a window-only pair)
// are redone by hertz_mindlin() itself. The arithmetic is that of hertz_mindlin(), operation for
// operation, so a contact gets the same bits either way (tested).
#include <cstdint>

#include "common/Vec3.hpp"
#include "dem/HertzMindlin.hpp"

namespace bedshear {

// What a batch needs of a grain pair beyond its separation (set_pair()).
struct PairInput {
  double ri = 0, rj = 0;                 // radii, m
  double r_eff = 0, m_eff = 0;           // R* and m*, constants of the pair its caller keeps
  Vec3 dv, dv_est;                       // v_i - v_j: mid-step and full-step estimate
  Vec3 wi, wj, wi_est, wj_est;           // spins: mid-step and full-step estimate
  Vec3 xi;                               // the tangential spring
  const LawCoefficients* law = nullptr;  // the pair's law, unless the batch has set_law()
};

// What a batch needs of a contact whose geometry the caller knows (set_contact()).
struct ContactInput {
  Vec3 n;                                // unit normal towards grain i
  double li = 0;                         // lever arm of i, m
  Vec3 v_step, v_est;                    // contact-point velocity of i relative to the other body
  double r_eff = 0, m_eff = 0;           // R*, m*
  Vec3 xi;                               // the tangential spring
  const LawCoefficients* law = nullptr;  // unless the batch has set_law()
};

class ContactBatch {
 public:
  static constexpr int capacity = 64;  // every array of a batch stays in L1

  bool full() const { return n_ == capacity; }
  int size() const { return static_cast<int>(n_); }
  void clear() { n_ = 0; }

  // The law of every contact to come, or null: each contact names its own. One law for all
  // saves gathering its constants contact by contact.
  void set_law(const LawCoefficients* law) { uniform_ = law; }

  // A pair of grains i and j in two steps. offer_pair() writes the caller's label `slot` and the
  // separation s = x_i - x_j (minimum image) at the end of the batch, and grows it only if
  // `keep` (a neighbour loop offers every pair without a branch); set_pair() completes pair m.
  // Pairs further apart than the sum of the radii only see the damping window.
  void offer_pair(std::int32_t slot, std::int32_t i, std::int32_t j, const Vec3& s, bool keep) {
    const long m = n_;
    slot_[m] = slot;
    i_[m] = i;
    j_[m] = j;
    put(n_v_, m, s);
    n_ += keep;
  }
  void set_pair(int m, const PairInput& p) {
    pairs_ = true;
    ri_[m] = p.ri;
    rj_[m] = p.rj;
    r_eff_[m] = p.r_eff;
    m_eff_[m] = p.m_eff;
    put(vs_, m, p.dv);
    put(ve_, m, p.dv_est);
    put(wi_, m, p.wi);
    put(wj_, m, p.wj);
    put(wie_, m, p.wi_est);
    put(wje_, m, p.wj_est);
    put(xi_, m, p.xi);
    law_[m] = p.law;
  }
  void add_pair(std::int32_t slot, std::int32_t i, std::int32_t j, const Vec3& s,
                const PairInput& p) {
    offer_pair(slot, i, j, s, true);
    set_pair(size() - 1, p);
  }
  std::int32_t i(int m) const { return i_[m]; }
  std::int32_t j(int m) const { return j_[m]; }
  std::int32_t slot(int m) const { return slot_[m]; }

  // A contact whose geometry the caller knows (walls), in two steps as pairs: offer_contact()
  // writes the label, grain i and the overlap d (<= 0: only the damping window); set_contact()
  // completes contact m. A batch holds pairs or contacts, not both.
  void offer_contact(std::int32_t slot, std::int32_t i, double d, bool keep) {
    const long m = n_;
    slot_[m] = slot;
    i_[m] = i;
    d_[m] = d;
    n_ += keep;
  }
  void set_contact(int m, const ContactInput& c) {
    pairs_ = false;
    j_[m] = -1;
    put(n_v_, m, c.n);
    li_[m] = c.li;
    lj_[m] = 0;
    put(vs_, m, c.v_step);
    put(ve_, m, c.v_est);
    r_eff_[m] = c.r_eff;
    m_eff_[m] = c.m_eff;
    put(xi_, m, c.xi);
    law_[m] = c.law;
  }
  void add_contact(std::int32_t slot, std::int32_t i, double d, const ContactInput& c) {
    offer_contact(slot, i, d, true);
    set_contact(size() - 1, c);
  }
  double overlap(int m) const { return d_[m]; }

  // The law over the batch: spring step dt, damping window h > 0.
  void evaluate(double dt, double h);

  Vec3 normal(int m) const { return get(n_v_, m); }
  double lever_i(int m) const { return li_[m]; }
  double lever_j(int m) const { return lj_[m]; }
  double r_eff(int m) const { return r_eff_[m]; }
  const LawCoefficients& law(int m) const { return uniform_ ? *uniform_ : *law_[m]; }
  bool touching(int m) const { return d_[m] > 0; }
  // Results: normal force (signed, > 0 repulsive), tangential force on i, updated spring; the
  // total force on i (fn n + ft) and the torques of the tangential force on i and on j (for a
  // wall contact, only the one on i).
  double fn(int m) const { return fn_[m]; }
  Vec3 ft(int m) const { return get(ft_, m); }
  Vec3 xi(int m) const { return get(xo_, m); }
  Vec3 force(int m) const { return get(f_, m); }
  Vec3 torque_i(int m) const { return get(ti_, m); }
  Vec3 torque_j(int m) const { return get(tj_, m); }
  // What the law was given, for the energy tally (dem/ContactEnergy.hpp): the spring before the
  // step and the contact-point velocities (for a pair, as the sweep resolved them).
  Vec3 xi_before(int m) const { return get(xi_, m); }
  Vec3 v_step(int m) const { return get(vs_, m); }
  Vec3 v_est(int m) const { return get(ve_, m); }

 private:
  struct Col3 {
    alignas(64) double x[capacity], y[capacity], z[capacity];
  };
  static void put(Col3& c, long m, const Vec3& v) {
    c.x[m] = v.x;
    c.y[m] = v.y;
    c.z[m] = v.z;
  }
  static Vec3 get(const Col3& c, long m) { return {c.x[m], c.y[m], c.z[m]}; }
  template <bool Pairs, bool Uniform>
  void sweep(double dt, double h);
  // What the caller adds to the grains: F = fn n + ft on i and the torques -l (n x ft).
  void put_loads(long m, double fn, double nx, double ny, double nz, double tx, double ty,
                 double tz, double li, double lj) {
    f_.x[m] = fn * nx + tx;
    f_.y[m] = fn * ny + ty;
    f_.z[m] = fn * nz + tz;
    const double cx = ny * tz - nz * ty, cy = nz * tx - nx * tz, cz = nx * ty - ny * tx;
    ti_.x[m] = -(li * cx);
    ti_.y[m] = -(li * cy);
    ti_.z[m] = -(li * cz);
    tj_.x[m] = -(lj * cx);
    tj_.y[m] = -(lj * cy);
    tj_.z[m] = -(lj * cz);
  }

  // long, not int (aliasing: docs/dem.md, "Performance").
  long n_ = 0;
  bool pairs_ = true;  // entries are grain pairs still to be resolved into contacts
  const LawCoefficients* uniform_ = nullptr;  // see set_law()
  std::int32_t slot_[capacity], i_[capacity], j_[capacity], redo_list_[capacity];
  const LawCoefficients* law_[capacity];
  // Inputs; for grain pairs the sweep turns the separation into the normal and the velocity
  // differences into contact-point velocities, and finds the overlap and the lever arms.
  Col3 n_v_, vs_, ve_, wi_, wj_, wie_, wje_, xi_;
  alignas(64) double ri_[capacity], rj_[capacity], d_[capacity], li_[capacity], lj_[capacity],
      r_eff_[capacity], m_eff_[capacity];
  // Law constants gathered per contact (without set_law), flags of the contacts to redo, outputs.
  // floor_: 0 when the normal force is clipped, -inf when kept.
  alignas(64) double kn_[capacity], kt_[capacity], cn_[capacity], ct_[capacity], mu_[capacity],
      floor_[capacity], redo_[capacity], fn_[capacity];
  Col3 ft_, xo_, f_, ti_, tj_;
};

}  // namespace bedshear
