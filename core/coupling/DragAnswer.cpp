#include "coupling/DragAnswer.hpp"

#include <cstdint>

namespace bedshear {

namespace {
// No sum over the grains: its additions would chain each grain to the one before. Each grain's
// force is read and written once (through locals: the arrays could alias as far as the compiler
// knows), with the additions in the order of the plain form (test DragAnswer.HasThePlainBits).
template <bool Pressure>
void answer(GrainSet& g, ReturnFlow& rf, const std::vector<double>& k, const std::vector<Vec3>& uf,
            std::vector<Vec3>& ledger, double h) {
  const double mean = 1.0 / static_cast<double>(rf.count + 1);
  const std::size_t n = g.size();
  const std::uint8_t* fixed = g.fixed.data();
  const Vec3* velocity = g.velocity.data();
  const Vec3 *seen = rf.vseen.data(), *u = uf.data();
  const double *kd = k.data(), *kr = rf.drag_k.data(),
               *kp = Pressure ? rf.pressure_k.data() : nullptr;
  Vec3 *force = g.force.data(), *led = ledger.data(), *vsum = rf.vsum.data();
  Vec3* drift_time = Pressure ? rf.drift_time.data() : nullptr;
  for (std::size_t i = 0; i < n; ++i) {
    const bool held = fixed[i] == GrainSet::kHeld, loose = fixed[i] == GrainSet::kFree;
    const Vec3 v = held ? Vec3{} : velocity[i];  // motion_velocity
    // The answer follows the interval's running mean: the return flow answers the grains'
    // drift, not their rattling within it (which the liquid at the fluid step cannot see).
    const Vec3 sum = vsum[i];
    const Vec3 drift = mean * (sum + v) - seen[i];
    const Vec3 F = kd[i] * (u[i] - v) - kr[i] * drift;
    Vec3 f = force[i];
    f += F;
    if (loose) led[i] += h * F;  // fixed grains pass their drag to their support
    vsum[i] = sum + v;
    if constexpr (Pressure) {
      f -= kp[i] * drift;  // the pressure gradient's part (ReturnFlow)
      drift_time[i] += h * drift;
    }
    force[i] = f;
  }
}
}  // namespace

void drag_answer(GrainSet& g, ReturnFlow& rf, const std::vector<double>& k,
                 const std::vector<Vec3>& uf, std::vector<Vec3>& ledger, double h, bool pressure) {
  if (pressure)
    answer<true>(g, rf, k, uf, ledger, h);
  else
    answer<false>(g, rf, k, uf, ledger, h);
}

}  // namespace bedshear
