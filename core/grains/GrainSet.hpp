#pragma once
// All grains, stored as one array per property so that loops over grains stream through memory.
#include <cstdint>
#include <numbers>
#include <vector>

#include "common/Vec3.hpp"
#include "grains/Permutation.hpp"

namespace bedshear {

struct GrainSet {
  std::vector<std::int64_t> id;  // stable identity: contact history and tracking follow it
  std::vector<Vec3> position;    // m
  std::vector<Vec3> velocity;    // m/s
  std::vector<Vec3> omega;       // rad/s
  // Full-step estimates of v and omega at the force evaluation, for velocity-dependent forces
  // (the integrator sets them, see sim/VelocityVerlet.hpp); not part of the state.
  std::vector<Vec3> velocity_estimate, omega_estimate;
  std::vector<Vec3> force;  // N, total force of the current step
  // N, the part of `force` that stays the same until the next fluid step (Effect.hpp,
  // hold_grain_forces): each DEM step's forces start from it. Empty without a fluid; rebuilt at
  // every fluid step, so not part of the state.
  std::vector<Vec3> held_force;
  std::vector<Vec3> torque;     // N m
  std::vector<double> radius;   // m
  std::vector<double> mass;     // kg
  std::vector<double> inertia;  // kg m^2, 2/5 m r^2
  std::vector<double>
      added_mass;            // kg, set by effects that treat inertia implicitly (virtual mass)
  std::vector<int> species;  // index into System::species
  // How the grain moves: kFree under its forces; kHeld in place (frozen beds, roughness
  // layers); kPrescribed at its velocity and angular velocity, held constant (drag checks).
  static constexpr std::uint8_t kFree = 0, kHeld = 1, kPrescribed = 2;
  std::vector<std::uint8_t> fixed;

  std::size_t size() const { return position.size(); }
  bool empty() const { return position.empty(); }

  // Appends a sphere of diameter d and density rho at rest.
  void add(std::int64_t grain_id, const Vec3& x, double diameter, double density, int species_index,
           const Vec3& v = {}, const Vec3& w = {});
  void reserve(std::size_t n);
  // The forces to the held ones (zero when none are held), the torques to zero.
  void clear_forces();
  // Every per-grain array in the new order (the estimates too, when sized).
  void permute(const Permutation& p);
  double volume(std::size_t i) const {
    return 4.0 / 3.0 * std::numbers::pi * radius[i] * radius[i] * radius[i];
  }
  // The velocity the grain moves with: zero when held, whatever `velocity` holds.
  Vec3 motion_velocity(std::size_t i) const { return fixed[i] == kHeld ? Vec3{} : velocity[i]; }
  double kinetic_energy() const;  // translational + rotational, J
  Vec3 momentum() const;          // kg m/s
};

}  // namespace bedshear
