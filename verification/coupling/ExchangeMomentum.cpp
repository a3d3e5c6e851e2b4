// Momentum budget of the coupled system with the real fluid solver: grains thrown through still
// liquid in a box periodic in x and y. The x-momentum of liquid and grains may change only by the
// shear on the bottom wall and the lid; the table gives the budget residual against the momentum
// the drag exchanged. It closes to round-off because (docs/coupling.md): the liquid's unknown is
// its momentum rho alpha u (convection in divergence form, alpha held over a step); the faces take
// the exchange through the adjoint of the sampling at the centres; and the grains feel the drag on
// the velocity the integrator actually applied it to (its own time average of the stages), with
// the wall shear taken at that same average.
#include <cmath>
#include <random>

#include "coupling/Drag.hpp"
#include "coupling/PressureGradientForce.hpp"
#include "coupling/VirtualMass.hpp"
#include "coupling/ViscousForce.hpp"
#include "coupling/VoidFraction.hpp"
#include "fluid/FluidEffect.hpp"
#include "verification/Report.hpp"
#include "verification/Timer.hpp"
#include "verification/coupling/CouplingScene.hpp"
#include "verification/coupling/MomentumBudget.hpp"

namespace bedshear::verify {

CaseResult exchange_momentum(const Options& opt) {
  Timer timer;
  CaseResult r;
  r.name = "exchange_momentum";
  r.summary =
      "Grains thrown in x through still liquid (periodic x and y, walls in z), with drag, "
      "pressure-gradient and viscous forces (and virtual mass): change of the total x-momentum "
      "(liquid on the solver's staggered faces, grains, impulse still owed by the coupling) minus "
      "the wall shear impulses the integrator applied, against the momentum the drag exchanged. "
      "Momentum conservation asks for round-off: the budget is a sum of about 1e4 terms of either "
      "sign, so 1e-12 of the exchange is the bound asserted.";
  Table t("x-momentum budget",
          {"kernel", "virtual mass", "exchanged [kg m/s]", "residual / exchanged", "wall [s]"});
  for (const std::string kernel : {"none", "centre", "divided", "gaussian"})
    for (bool vm : {false, true}) {
      if (opt.quick && (kernel == "centre" || kernel == "none") && vm) continue;
      Timer run;
      System sys;
      const double d = 0.002;
      periodic_box(sys, {0.012, 0.012, 0.012});
      sys.clock.dt = 1e-6;
      sys.clock.coupling_interval = 100;
      std::mt19937_64 rng(4);
      std::uniform_real_distribution<double> u(0, 1);
      for (int i = 0; i < 30; ++i)
        sys.grains.add(i, {0.012 * u(rng), 0.012 * u(rng), 0.003 + 0.006 * u(rng)}, d, 2500, 0,
                       {0.05 + 0.05 * u(rng), 0, 0});
      std::vector<std::unique_ptr<Effect>> effects;
      effects.push_back(make_effect<FluidEffect>(sys, {{"cells", cells(8, 8, 8)}}));
      if (kernel != "none") effects.push_back(make_effect<VoidFraction>(sys, {{"kernel", kernel}}));
      effects.push_back(make_effect<Drag>(sys));
      if (kernel != "none") {  // without a void fraction the liquid fills the cells: drag only
        effects.push_back(make_effect<PressureGradientForce>(sys));
        effects.push_back(make_effect<ViscousForce>(sys));
      }
      if (vm) effects.push_back(make_effect<VirtualMass>(sys));
      Simulation sim(std::move(sys), std::move(effects));
      sim.initialise();
      auto* fe = dynamic_cast<FluidEffect*>(sim.find("fluid"));
      auto* drag = dynamic_cast<Drag*>(sim.find("drag"));
      auto* vme = dynamic_cast<VirtualMass*>(sim.find("virtual_mass"));
      auto* pgf = dynamic_cast<PressureGradientForce*>(sim.find("pressure_gradient"));
      auto total = [&] {
        const System& s = sim.system();
        const GrainSet& g = s.grains;
        std::vector<Vec3> vs(g.size());
        double p = liquid_momentum_x(*fe, *s.fluid);
        for (std::size_t i = 0; i < g.size(); ++i) {
          vs[i] = g.velocity[i] + (0.5 * s.clock.dt / (g.mass[i] + g.added_mass[i])) * g.force[i];
          p += g.mass[i] * vs[i].x;
        }
        p -= drag->pending_impulse(s).x;
        if (vme) p -= vme->pending_impulse(s, vs).x;
        if (pgf) p -= pgf->pending_impulse(s).x;
        return p;
      };
      const double p0 = total();
      double grains0 = 0;
      for (std::size_t i = 0; i < sim.system().grains.size(); ++i)
        grains0 += sim.system().grains.mass[i] * sim.system().grains.velocity[i].x;
      double wall_impulse = 0;
      for (int s = 0; s < 30; ++s) {
        sim.step();
        // Wall shear over the step, as the integrator applied it: at its mean velocity.
        const VansSolver& sv = fe->solver();
        wall_impulse -= (sv.bottom_force_x(sv.mean_velocity()) +
                         sv.lid_force_x(sv.mean_velocity(), sv.mean_lid_velocity())) *
                        sim.system().clock.fluid_dt();
      }
      double grains1 = 0;
      for (std::size_t i = 0; i < sim.system().grains.size(); ++i)
        grains1 += sim.system().grains.mass[i] * sim.system().grains.velocity[i].x;
      const double exchanged = grains0 - grains1;
      const double residual = total() - p0 - wall_impulse;
      t.add_row(
          {kernel, std::string(vm ? "on" : "off"), exchanged, residual / exchanged, run.seconds()});
      r.checks.push_back({"x-momentum budget residual / exchanged, kernel " + kernel +
                              (vm ? ", virtual mass" : ""),
                          residual / exchanged, 0.0, 1e-12, false,
                          "momentum conservation of liquid + grains (round-off)"});
    }
  r.tables.push_back(t);
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
