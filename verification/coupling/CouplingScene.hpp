#pragma once
// Small helpers for the coupling cases: effects built from their schema defaults plus overrides,
// in the order given, as a scene file would list them.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/Params.hpp"
#include "sim/TimeLoop.hpp"

namespace bedshear::verify {

template <class E>
std::unique_ptr<Effect> make_effect(System& sys, const std::map<std::string, Value>& set = {}) {
  Params p = Params::defaults(E::schema());
  for (const auto& [k, v] : set) p.set(k, v);
  return std::make_unique<E>(p, sys);
}

// A domain periodic in x and y with walls at the bottom and top (the top at rest unless a lid
// velocity is given).
inline void periodic_box(System& sys, const Vec3& size, double lid_velocity = 0) {
  sys.domain.lo = {0, 0, 0};
  sys.domain.hi = size;
  sys.domain.periodic[0] = sys.domain.periodic[1] = true;
  sys.domain.periodic[2] = false;
  sys.domain.lid = lid_velocity != 0;
  sys.domain.lid_schedule.t = {0.0};
  sys.domain.lid_schedule.u = {lid_velocity};
}

inline std::vector<double> cells(int nx, int ny, int nz) {
  return {static_cast<double>(nx), static_cast<double>(ny), static_cast<double>(nz)};
}

}  // namespace bedshear::verify
