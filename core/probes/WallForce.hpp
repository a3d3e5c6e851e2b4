#pragma once
// Probe `wall_force`: the contact force of the grains on each wall and on the lid, and its
// impulse since the start, as velocity Verlet applies it (the first and the latest force
// evaluation count half a step, every other one a whole step): the grains' momentum changes by
// minus the sum of these impulses plus the other forces' impulses. With the liquid, also the
// liquid's shear on the floor, the lid and the side walls, mu du/dn from the cell centres next
// to the wall (half a cell away), and its impulse over the fluid steps by the trapezoid rule
// (the forces of the states each step starts from and ends at: second order in the step).
#include <array>
#include <string>
#include <vector>

#include "common/Params.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

class WallForce final : public Effect {
 public:
  static SectionSchema schema();
  WallForce(const Params&, System&) {}
  std::string_view name() const override { return "wall_force"; }
  void setup(System& sys) override;
  void grains_to_cells(System& sys) override;
  void fluid_advanced(System& sys, double dt) override;
  void grain_forces_added(System& sys) override;
  void probe(const System& sys, std::map<std::string, double>& out) const override;
  void save(StateWriter& w) const override;
  void load(const StateReader& r) override;

  // The liquid's shear force on the floor (0) and the lid (1), N, with the lid's speed at `time`
  // (by default the clock's).
  static Vec3 liquid_shear(const System& sys, bool lid);
  static Vec3 liquid_shear(const System& sys, bool lid, double time);
  // On the side wall y = 0 (low) or y = W (high), mu u / (dy/2) over the cells next to it; none
  // when y is periodic.
  static Vec3 liquid_side_shear(const System& sys, bool high);

 private:
  std::vector<std::string> names_;
  std::vector<Vec3> load_;     // per wall, the latest evaluation's force, N
  std::vector<Vec3> impulse_;  // per wall, the evaluations so far at full weight, N s
  // The liquid's forces on floor, lid, y_low, y_high: impulses (N s), and the forces at the start
  // of the fluid step under way.
  static std::array<Vec3, 4> liquid_forces(const System& sys, double time);
  std::array<Vec3, 4> liquid_impulse_{}, start_{};
  double first_weight_ = 0.5;  // weight of the next evaluation (half for the first of a run)
};

}  // namespace bedshear
