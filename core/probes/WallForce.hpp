#pragma once
// Probe `wall_force`: the contact force of the grains on each wall and on the lid, and its
// impulse since the start, as velocity Verlet applies it (the first and the latest force
// evaluation count half a step, every other one a whole step): the grains' momentum changes by
// minus the sum of these impulses plus the other forces' impulses. With the liquid, also the
// liquid's shear on the floor and the lid, mu du/dz from the cell centres next to the wall
// (half a cell away), and its impulse over the fluid steps, and on the side walls.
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
  void fluid_advanced(System& sys, double dt) override;
  void grain_forces_added(System& sys) override;
  void probe(const System& sys, std::map<std::string, double>& out) const override;
  void save(StateWriter& w) const override;
  void load(const StateReader& r) override;

  // The liquid's shear force on the floor (0) and the lid (1), N.
  static Vec3 liquid_shear(const System& sys, bool lid);
  // On the side wall y = 0 (low) or y = W (high), mu u / (dy/2) over the cells next to it; none
  // when y is periodic.
  static Vec3 liquid_side_shear(const System& sys, bool high);

 private:
  std::vector<std::string> names_;
  std::vector<Vec3> load_;     // per wall, the latest evaluation's force, N
  std::vector<Vec3> impulse_;  // per wall, the evaluations so far at full weight, N s
  Vec3 liquid_impulse_[2];     // floor, lid, N s
  double first_weight_ = 0.5;  // weight of the next evaluation (half for the first of a run)
};

}  // namespace bedshear
