// Buoyancy: three layers of 3 mm grains resting on the floor (held fixed) in still liquid, with
// every fluid force on (drag, pressure gradient, viscous stress, virtual mass). Each grain must
// feel a vertical fluid force rho_f V_p g (Archimedes) within 1 %, whatever the kernel and the
// cell size, including the bottom layer whose kernel reaches through the floor.
#include <cmath>
#include <numbers>

#include "coupling/Drag.hpp"
#include "coupling/PressureGradientForce.hpp"
#include "coupling/VirtualMass.hpp"
#include "coupling/ViscousForce.hpp"
#include "coupling/VoidFraction.hpp"
#include "dem/Gravity.hpp"
#include "fluid/FluidEffect.hpp"
#include "verification/Report.hpp"
#include "verification/Timer.hpp"
#include "verification/coupling/CouplingScene.hpp"

namespace bedshear::verify {

CaseResult buoyancy(const Options& opt) {
  Timer timer;
  CaseResult r;
  r.name = "buoyancy";
  r.summary =
      "Three layers of fixed 3 mm grains (simple cubic, touching, the lowest on the floor) in "
      "still liquid with all fluid forces on: the vertical fluid force on each grain against "
      "Archimedes' rho_f V_p g.";
  const double d = 0.003, rho_f = 931, g = 9.81;
  Table t("Vertical fluid force over rho_f V_p g, after 20 fluid steps",
          {"kernel", "cell/grain", "min F_z/(rho_f V_p g) - 1", "max F_z/(rho_f V_p g) - 1",
           "max |F_x, F_y| / (rho_f V_p g)", "wall [s]"});
  const std::vector<double> ratios =
      opt.quick ? std::vector<double>{0.5, 1} : std::vector<double>{0.5, 1, 2};
  for (const std::string kernel : {"divided", "gaussian"})
    for (double ratio : ratios) {
      Timer run_timer;
      System sys;
      periodic_box(sys, {4 * d, 4 * d, 10 * d});
      sys.clock.dt = 1e-6;
      sys.clock.coupling_interval = 100;
      std::int64_t id = 0;
      for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 4; ++j)
          for (int i = 0; i < 4; ++i) {
            sys.grains.add(id++, {(i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d}, d, 2500, 0);
            sys.grains.fixed.back() = 1;
          }
      const int n = static_cast<int>(std::lround(4 / ratio));
      const int nz = static_cast<int>(std::lround(10 / ratio));
      std::vector<std::unique_ptr<Effect>> effects;
      effects.push_back(make_effect<Gravity>(sys));
      effects.push_back(make_effect<FluidEffect>(sys, {{"cells", cells(n, n, nz)}}));
      effects.push_back(make_effect<VoidFraction>(sys, {{"kernel", kernel}}));
      effects.push_back(make_effect<Drag>(sys));
      effects.push_back(make_effect<PressureGradientForce>(sys));
      effects.push_back(make_effect<ViscousForce>(sys));
      effects.push_back(make_effect<VirtualMass>(sys));
      Simulation sim(std::move(sys), std::move(effects));
      for (int s = 0; s < 20; ++s) sim.step();
      const GrainSet& gr = sim.system().grains;
      double lo = 1e9, hi = -1e9, side = 0;
      for (std::size_t i = 0; i < gr.size(); ++i) {
        const Vec3 fluid = gr.force[i] - gr.mass[i] * sim.system().gravity;
        const double ref = rho_f * gr.volume(i) * g;
        lo = std::min(lo, fluid.z / ref);
        hi = std::max(hi, fluid.z / ref);
        side = std::max(side, std::hypot(fluid.x, fluid.y) / ref);
      }
      t.add_row({kernel, ratio, lo - 1, hi - 1, side, run_timer.seconds()});
      const std::string what = kernel + ", cell/grain " + std::to_string(ratio).substr(0, 3);
      r.checks.push_back(
          {"smallest F_z / (rho_f V g), " + what, lo, 1.0, 0.01, true, "Archimedes"});
      r.checks.push_back({"largest F_z / (rho_f V g), " + what, hi, 1.0, 0.01, true, "Archimedes"});
    }
  r.tables.push_back(t);
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
