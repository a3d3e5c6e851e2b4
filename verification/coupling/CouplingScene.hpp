#pragma once
// Small helpers for the coupling cases (effects are built with sim/MakeEffect.hpp).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/Params.hpp"
#include "sim/MakeEffect.hpp"
#include "sim/Simulation.hpp"

namespace bedshear::verify {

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
