#pragma once
// One DEM step of the drag on every grain and of the return flow's answer (Drag, ReturnFlow):
//   drift = (vsum + v) / (count + 1) - vseen,   F = k (u_f - v) - k_r drift,
//   force += F, ledger += h F (free grains), vsum += v,
// and with `pressure` the pressure gradient's part: force -= k_p drift, drift_time += h drift.
// v is the grain's motion velocity (zero when held).
#include <vector>

#include "common/Vec3.hpp"
#include "coupling/ReturnFlow.hpp"
#include "grains/GrainSet.hpp"

namespace bedshear {

void drag_answer(GrainSet& g, ReturnFlow& rf, const std::vector<double>& k,
                 const std::vector<Vec3>& uf, std::vector<Vec3>& ledger, double h, bool pressure);

}  // namespace bedshear
