#include "grains/GrainSet.hpp"

#include <algorithm>

namespace bedshear {

void GrainSet::add(std::int64_t grain_id, const Vec3& x, double diameter, double density,
                   int species_index, const Vec3& v, const Vec3& w) {
  const double r = 0.5 * diameter;
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  id.push_back(grain_id);
  position.push_back(x);
  velocity.push_back(v);
  omega.push_back(w);
  force.push_back({});
  torque.push_back({});
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.4 * m * r * r);
  added_mass.push_back(0.0);
  species.push_back(species_index);
  fixed.push_back(0);
}

void GrainSet::reserve(std::size_t n) {
  id.reserve(n);
  position.reserve(n);
  velocity.reserve(n);
  omega.reserve(n);
  force.reserve(n);
  torque.reserve(n);
  radius.reserve(n);
  mass.reserve(n);
  inertia.reserve(n);
  added_mass.reserve(n);
  species.reserve(n);
  fixed.reserve(n);
}

void GrainSet::permute(const Permutation& p) {
  bedshear::permute(id, p);
  bedshear::permute(position, p);
  bedshear::permute(velocity, p);
  bedshear::permute(omega, p);
  bedshear::permute(velocity_estimate, p);
  bedshear::permute(omega_estimate, p);
  bedshear::permute(force, p);
  bedshear::permute(held_force, p);
  bedshear::permute(torque, p);
  bedshear::permute(radius, p);
  bedshear::permute(mass, p);
  bedshear::permute(inertia, p);
  bedshear::permute(added_mass, p);
  bedshear::permute(species, p);
  bedshear::permute(fixed, p);
}

void GrainSet::clear_forces() {
  if (held_force.size() == force.size())
    std::copy(held_force.begin(), held_force.end(), force.begin());
  else
    for (auto& f : force) f = {};
  for (auto& t : torque) t = {};
}

double GrainSet::kinetic_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < size(); ++i)
    e += 0.5 * mass[i] * norm2(velocity[i]) + 0.5 * inertia[i] * norm2(omega[i]);
  return e;
}

Vec3 GrainSet::momentum() const {
  Vec3 p;
  for (std::size_t i = 0; i < size(); ++i) p += mass[i] * velocity[i];
  return p;
}

}  // namespace bedshear
