#pragma once
// Grain-wall contacts on the planes at the non-periodic sides of the domain; the top plane
// z = hi.z is the lid, moving in +x with domain.lid_schedule when domain.lid is set.
// Same Hertz-Mindlin law as grain-grain contacts with R* = R, m* = m and
//   convention "half_space" (LIGGGHTS): the wall is a half-space of a material (by default the
//     grain's own), E* = [(1-nu^2)/E + (1-nu_w^2)/E_w]^-1, i.e. E/(2(1-nu^2)) for the same
//     material;
//   convention "rigid": E* = E/(1-nu^2), G* = E/(2(2-nu)(1+nu)).
// Restitution, friction and rolling friction are the grain material's. Wall index (for the
// contact list, j = -1 - index): axes in order x, y, z, low side before high side.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/Params.hpp"
#include "dem/ContactBatch.hpp"
#include "dem/ContactLawTable.hpp"
#include "dem/ContactRecords.hpp"
#include "dem/HertzMindlin.hpp"
#include "sim/Domain.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

struct WallPlane {
  int axis = 2;
  bool high = false;  // the plane at hi[axis] (normal -e_axis), else at lo[axis] (normal +e_axis)
  bool lid = false;   // moves in +x with the lid schedule

  // Distance of x from the plane, > 0 inside the box: sign * (x[axis] - origin).
  double sign() const { return high ? -1.0 : 1.0; }
  double origin(const Domain& d) const { return high ? d.hi[axis] : d.lo[axis]; }
  double gap(const Vec3& x, const Domain& d) const { return sign() * ((&x.x)[axis] - origin(d)); }
  Vec3 normal() const {  // into the box
    Vec3 n{};
    n[axis] = sign();
    return n;
  }
};

class Walls final : public Effect {
 public:
  static SectionSchema schema();
  Walls(const Params& p, System& sys);
  std::string_view name() const override { return "walls"; }

  void setup(System& sys) override;
  void add_grain_forces(System& sys) override;
  StepLimit step_limit(const System& sys) const override;
  void validate(const System& sys) const override;  // no grain starts above max_impact_speed
  void reorder(System& sys, const Permutation& p) override;
  void probe(const System& sys, std::map<std::string, double>& out) const override;
  void publish(const System& sys, std::vector<Dataset>& out) const override;
  GrainForce grain_force() const override {
    return {"force_contact_walls", "contact", "Hertz-Mindlin force from the walls and the lid"};
  }
  void save(StateWriter& w) const override;
  void load(const StateReader& r) override;

  const std::vector<WallPlane>& planes() const { return planes_; }
  const PairLaw& law(int material) const { return laws_.law(material); }
  std::size_t contact_count() const;

 private:
  bool rigid_;
  bool clip_;
  std::string wall_material_;
  double max_impact_speed_;
  double skin_;
  // Per plane, the grains within the skin of it when listed; then, per grain, its coordinates
  // along the planes' axes (the listing holds until one has changed by half the skin).
  std::vector<std::vector<std::int32_t>> near_;
  std::vector<double> at_listing_;  // grain i, axis a: i * axes_.size() + a
  std::vector<int> axes_;           // the axes with planes, in order
  std::vector<WallPlane> planes_;
  ContactLawTable laws_;       // per grain material
  std::vector<int> material_;  // per grain
  ContactSlots slots_;         // per (grain, plane): slot i * planes + plane
  std::unique_ptr<ContactBatch> batch_;
  std::vector<std::int64_t> ids_;
  bool started_ = false;                      // see save_contact_history()
  const Vec3 *ve_ = nullptr, *we_ = nullptr;  // velocities of this evaluation's damping
  double u_lid_ = 0;                          // lid speed of this evaluation
  bool loaded_ = false;

  void flush(System& sys, double dt, double h);     // evaluates the batch and adds its forces
  void tally_energy(System& sys, double dt) const;  // the batch's energy, with the lid's work
  void list_near(const System& sys);
};

}  // namespace bedshear
