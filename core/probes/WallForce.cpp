#include "probes/WallForce.hpp"

#include <algorithm>

#include "common/Flatten.hpp"
#include "probes/WallNames.hpp"

namespace bedshear {

SectionSchema WallForce::schema() {
  return {"wall_force",
          "Time series of the contact force of the grains on each wall and the lid "
          "(wall_force/<wall>/x|y|z, N) and its impulse since the start "
          "(wall_force/<wall>/impulse_x|y|z, N s), walls named x_low, x_high, y_low, y_high, "
          "floor, lid; with the fluid also the liquid's shear on the floor and the lid "
          "(wall_force/<wall>/liquid_x|y, liquid_impulse_x|y) and on the side walls "
          "(wall_force/y_low|y_high/liquid_x|z, liquid_impulse_x|z), the impulses by the "
          "trapezoid rule over each fluid step.",
          {},
          {"walls"}};
}

void WallForce::setup(System& sys) {
  names_ = wall_names(sys.domain);
  if (impulse_.size() != names_.size()) impulse_.assign(names_.size(), {});
}

Vec3 WallForce::liquid_shear(const System& sys, bool lid) {
  return liquid_shear(sys, lid, sys.clock.time);
}

Vec3 WallForce::liquid_shear(const System& sys, bool lid, double time) {
  const FluidField& f = *sys.fluid;
  const Grid& g = f.grid;
  const int k = lid ? g.nz - 1 : 0;
  const double u_wall = lid && sys.domain.lid ? sys.domain.lid_schedule.velocity(time) : 0;
  const double h = 0.5 * g.dz(k), area = g.dx() * g.dy();
  Vec3 F;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const Vec3& u = f.u[g.index(i, j, k)];
      // On the floor the liquid above drags it along u; on the lid it holds the lid back.
      const Vec3 slip = lid ? Vec3{u.x - u_wall, u.y, 0} : Vec3{u.x, u.y, 0};
      F += (f.viscosity * area / h) * slip;
    }
  return F;
}

Vec3 WallForce::liquid_side_shear(const System& sys, bool high) {
  const FluidField& f = *sys.fluid;
  const Grid& g = f.grid;
  if (g.periodic_y) return {};
  const int j = high ? g.ny - 1 : 0;
  const double h = 0.5 * g.dy();
  Vec3 F;
  for (int k = 0; k < g.nz; ++k)
    for (int i = 0; i < g.nx; ++i) {
      const Vec3& u = f.u[g.index(i, j, k)];
      F += (f.viscosity * g.dx() * g.dz(k) / h) * Vec3{u.x, 0, u.z};
    }
  return F;
}

// The liquid's wall forces of the state a fluid step starts from (the clock is at its start)
// and of the state it ends at, for the trapezoid rule over the step: second order in the fluid
// step.
std::array<Vec3, 4> WallForce::liquid_forces(const System& sys, double time) {
  return {liquid_shear(sys, false, time), liquid_shear(sys, true, time),
          liquid_side_shear(sys, false), liquid_side_shear(sys, true)};
}

// Before the fluid step (the first phase of one): the state it starts from.
void WallForce::grains_to_cells(System& sys) {
  start_ = liquid_forces(sys, sys.clock.time);
}

void WallForce::fluid_advanced(System& sys, double dt) {
  const std::array<Vec3, 4> end = liquid_forces(sys, sys.clock.time + dt);
  for (std::size_t w = 0; w < end.size(); ++w)
    liquid_impulse_[w] += (0.5 * dt) * (start_[w] + end[w]);
}

void WallForce::grain_forces_added(System& sys) {
  const double w = first_weight_ * sys.clock.dt;
  load_ = sys.wall_load;
  load_.resize(impulse_.size());
  for (std::size_t p = 0; p < impulse_.size(); ++p) impulse_[p] += w * load_[p];
  first_weight_ = 1.0;
}

void WallForce::probe(const System& sys, std::map<std::string, double>& out) const {
  const char* xyz[3] = {"x", "y", "z"};
  for (std::size_t p = 0; p < names_.size(); ++p) {
    const std::string at = "wall_force/" + names_[p] + "/";
    const Vec3 F = p < load_.size() ? load_[p] : Vec3{};
    // The latest evaluation's second half-kick is not applied yet: it counts half.
    const Vec3 I = impulse_.at(p) - 0.5 * sys.clock.dt * F;
    for (int a = 0; a < 3; ++a) {
      out[at + xyz[a]] = F[a];
      out[at + "impulse_" + xyz[a]] = I[a];
    }
  }
  if (!sys.fluid) return;
  for (int lid = 0; lid < 2; ++lid) {
    const std::string at = std::string("wall_force/") + (lid ? "lid" : "floor") + "/";
    const Vec3 F = liquid_shear(sys, lid == 1);
    for (int a = 0; a < 2; ++a) {
      out[at + "liquid_" + xyz[a]] = F[a];
      out[at + "liquid_impulse_" + xyz[a]] = liquid_impulse_[lid][a];
    }
  }
  if (sys.fluid->grid.periodic_y) return;
  for (int high = 0; high < 2; ++high) {
    const std::string at = std::string("wall_force/") + (high ? "y_high" : "y_low") + "/";
    const Vec3 F = liquid_side_shear(sys, high == 1);
    out[at + "liquid_x"] = F.x;
    out[at + "liquid_z"] = F.z;
    out[at + "liquid_impulse_x"] = liquid_impulse_[2 + high].x;
    out[at + "liquid_impulse_z"] = liquid_impulse_[2 + high].z;
  }
}

void WallForce::save(StateWriter& w) const {
  w.put("wall_force/load", flatten(load_));
  w.put("wall_force/impulse", flatten(impulse_));
  w.put("wall_force/liquid_impulse",
        flatten(std::vector<Vec3>(liquid_impulse_.begin(), liquid_impulse_.end())));
}

void WallForce::load(const StateReader& r) {
  load_ = unflatten(r.get_real("wall_force/load"));
  impulse_ = unflatten(r.get_real("wall_force/impulse"));
  const auto l = unflatten(r.get_real("wall_force/liquid_impulse"));
  // Checkpoints of earlier versions hold the floor and the lid only.
  liquid_impulse_ = {};
  for (std::size_t w = 0; w < std::min(l.size(), liquid_impulse_.size()); ++w)
    liquid_impulse_[w] = l[w];
  first_weight_ = 1.0;  // the restored forces' first half-kick is in the saved impulse
}

}  // namespace bedshear
