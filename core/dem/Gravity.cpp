#include "dem/Gravity.hpp"

namespace bedshear {

SectionSchema Gravity::schema() {
  return {"gravity",
          "Gravitational acceleration on grains and liquid.",
          {vector3("g", "m/s^2", "acceleration of gravity").def(Vec3{0, 0, -9.81})},
          {}};
}

Gravity::Gravity(const Params& p, System& sys) : g_(p.vector3("g")) {
  sys.gravity = g_;
}

void Gravity::setup(System& sys) {
  sys.gravity = g_;
  if (sys.fluid) sys.fluid->gravity = g_;
}

void Gravity::add_grain_forces(System& sys) {
  GrainSet& gr = sys.grains;
  for (std::size_t i = 0; i < gr.size(); ++i) gr.force[i] += gr.mass[i] * g_;
}

}  // namespace bedshear
