#pragma once
// Momentum budget of grains and liquid, for checks: the total momentum may change only by gravity
// and the impulses of the walls and the lid on the grains (their contacts) and on the liquid (its
// shear). Counted as the coupling counts it (docs/coupling.md): the liquid's x-momentum on the
// solver's staggered faces, the grains at their half-kicked velocities (the latest force
// evaluation whole), minus the impulse the drag and the virtual mass still owe the liquid; the
// liquid's wall shear at the mean velocity the integrator applied over each fluid step.
#include "common/Vec3.hpp"

namespace bedshear {
class Simulation;
class FluidEffect;
struct FluidField;
}  // namespace bedshear

namespace bedshear::verify {

// x-momentum of the liquid on the solver's x-faces: rho alpha_face V_face u_face, alpha_face the
// mean of the two cells (as the solver interpolates it).
double liquid_momentum_x(FluidEffect& fe, const FluidField& f);

class MomentumBudget {
 public:
  // After sim.initialise(); `g` is the gravity the scene applies. With the liquid only x is
  // counted (its other axes are not kept on the faces here).
  MomentumBudget(Simulation& sim, const Vec3& g);
  void after_fluid_step();  // call after every sim.step()
  bool all_axes() const { return all_axes_; }
  // Change of the total minus what gravity and the walls gave, kg m/s, per axis.
  Vec3 residual() const;
  // The momentum that moved: largest sum m |v| of the grains and |liquid| plus every external
  // impulse, per axis, kg m/s.
  Vec3 scale() const { return scale_; }

 private:
  Vec3 total() const;
  Vec3 wall_contacts() const;  // the walls' contact impulse on the grains, latest whole
  Simulation& sim_;
  Vec3 g_;
  bool all_axes_;
  double mass_ = 0;
  double t0_ = 0;
  Vec3 total0_, contacts0_;
  double liquid_shear_ = 0;  // x impulse of the liquid's wall shear on the liquid
  Vec3 scale_;
};

}  // namespace bedshear::verify
