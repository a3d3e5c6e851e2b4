#include "verification/coupling/SettlingRun.hpp"

#include <cmath>
#include <numbers>

#include "coupling/CouplingState.hpp"
#include "coupling/Drag.hpp"
#include "coupling/DragLaw.hpp"
#include "coupling/PressureGradientForce.hpp"
#include "coupling/VirtualMass.hpp"
#include "coupling/ViscousForce.hpp"
#include "coupling/VoidFraction.hpp"
#include "dem/Gravity.hpp"
#include "fluid/FluidEffect.hpp"
#include "verification/Timer.hpp"
#include "verification/coupling/CouplingScene.hpp"

namespace bedshear::verify {

using namespace settling;

SettlingResult settle(const Settling& s) {
  Timer timer;
  System sys;
  int n_xy, n_z;
  Vec3 size;
  if (s.two_way) {
    // 12 d wide (periodic), 16 d tall: the grain starts at mid-height.
    n_xy = static_cast<int>(std::lround(kWidth / s.cell_ratio));
    n_z = static_cast<int>(std::lround(kHeight / s.cell_ratio));
    size = {kWidth * kD, kWidth * kD, kHeight * kD};
  } else {
    n_xy = 2;
    n_z = 4;
    size = {4 * kD, 4 * kD, 8 * kD};
  }
  periodic_box(sys, size);
  sys.clock.dt = 1e-6;
  sys.clock.coupling_interval = 100;  // the paper's steps
  sys.grains.add(0, {0.5 * size.x + 0.1 * kD, 0.5 * size.y + 0.1 * kD, 0.55 * size.z}, kD, kRhoP,
                 0);
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(make_effect<Gravity>(sys));
  effects.push_back(make_effect<FluidEffect>(sys, {{"cells", cells(n_xy, n_xy, n_z)}}));
  if (!s.kernel.empty()) {
    std::map<std::string, Value> vf{{"kernel", s.kernel}};
    if (s.width > 0) vf["width"] = s.width;
    effects.push_back(make_effect<VoidFraction>(sys, vf));
  }
  effects.push_back(make_effect<Drag>(
      sys, {{"law", s.law}, {"two_way", s.two_way}, {"self_induced", s.self_induced}}));
  effects.push_back(make_effect<PressureGradientForce>(sys));
  effects.push_back(make_effect<ViscousForce>(sys));
  effects.push_back(make_effect<VirtualMass>(sys, {{"two_way", s.two_way}}));
  Simulation sim(std::move(sys), std::move(effects));
  SettlingResult r;
  r.cells = n_xy * n_xy * n_z;
  while (sim.system().clock.time < s.t_end - 1e-9) {
    sim.step();
    r.t.push_back(sim.system().clock.time);
    r.v.push_back(-sim.system().grains.velocity[0].z);
    if (s.two_way)
      r.alpha_t.push_back(grain_weights(sim.system()).sample(0, sim.system().fluid->alpha));
    if (!std::isfinite(r.v.back())) break;
  }
  System& fs = sim.system();
  const GrainWeights& w = grain_weights(fs);
  r.alpha = w.sample(0, fs.fluid->alpha);
  r.slip_fluid = -w.sample(0, fs.fluid->u).z;
  r.wall = timer.seconds();
  return r;
}

double law_terminal_velocity(const std::string& law, double alpha) {
  const auto drag = make_drag_law(law);
  const double weight = (kRhoP - kRhoF) * std::numbers::pi / 6 * kD * kD * kD * kG;
  double lo = 0, hi = 1;
  for (int it = 0; it < 200; ++it) {
    const double v = 0.5 * (lo + hi);
    (drag->coefficient({kD, alpha, v, kRhoF, kMu}) * v > weight ? hi : lo) = v;
  }
  return 0.5 * (lo + hi);
}

}  // namespace bedshear::verify
