#include "verification/hard/StabilityScan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>

#include "common/Error.hpp"
#include "effects/Registry.hpp"
#include "scene/Build.hpp"
#include "scene/SceneReader.hpp"
#include "sim/Simulation.hpp"
#include "sim/StateCheck.hpp"
#include "verification/Timer.hpp"
#include "verification/coupling/MomentumBudget.hpp"

namespace bedshear::verify {

namespace {

constexpr double kPaperDt = 1e-6;
constexpr double kSolidTolerance = 1e-12;     // round-off of the kernel's sums
constexpr double kMomentumTolerance = 1e-10;  // round-off of a sum over every step and grain
constexpr double kEnergyTolerance = 0.01;     // of the energy that passed through the grains

std::map<std::string, double> probes(const Simulation& sim) {
  std::map<std::string, double> out;
  for (const auto& e : sim.effects()) e->probe(sim.system(), out);
  return out;
}

double value_or(const std::map<std::string, double>& p, const std::string& key, double v) {
  const auto i = p.find(key);
  return i == p.end() ? v : i->second;
}

// The fastest a grain can move by what the box holds at the start (see the header).
double speed_bound(const Simulation& sim, const HardScene& hs, double elastic0) {
  const System& s = sim.system();
  const GrainSet& g = s.grains;
  double v0 = 0, m_min = std::numeric_limits<double>::infinity(), ratio = 1;
  for (std::size_t i = 0; i < g.size(); ++i) {
    v0 = std::max(v0, norm(g.velocity[i]));
    m_min = std::min(m_min, g.mass[i]);
    const double rho_p = g.mass[i] / (std::numbers::pi / 6 * std::pow(2 * g.radius[i], 3));
    ratio = std::max(ratio, std::abs(rho_p - hs.fluid_density) / rho_p);
  }
  const double height = s.domain.hi.z - s.domain.lo.z;
  return v0 + hs.lid_speed + std::sqrt(2 * norm(hs.g) * ratio * height) +
         std::sqrt(2 * elastic0 / m_min);
}

// Watches the run after every fluid step; returns early once an invariant has failed for good.
void watch(Simulation& sim, const HardScene& hs, HardOutcome& o) {
  sim.initialise();
  const auto p0 = probes(sim);
  const double balance0 = p0.at("energy/balance");
  const double bound = speed_bound(sim, hs, p0.at("energy/elastic"));
  MomentumBudget budget(sim, hs.g);
  double passed_through = 0;
  const double dt = sim.system().clock.dt;
  while (sim.system().clock.time + 0.5 * dt < hs.end_time) {
    sim.step();
    check_state(sim.system());
    budget.after_fluid_step();
    const auto p = probes(sim);
    double vmax = 0;
    for (const Vec3& v : sim.system().grains.velocity) vmax = std::max(vmax, norm(v));
    o.speed_over_bound = std::max(o.speed_over_bound, vmax / bound);
    o.min_alpha = std::min(o.min_alpha, value_or(p, "void_fraction/min_alpha", 1));
    o.solid_volume_error =
        std::max(o.solid_volume_error, value_or(p, "void_fraction/solid_volume_error", 0));
    double through = p.at("energy/kinetic") + p.at("energy/elastic") + p.at("energy/dissipated");
    for (const char* w : {"work_gravity", "work_lid", "work_liquid", "work_held"})
      through += std::abs(p.at(std::string("energy/") + w));
    passed_through = std::max(passed_through, through);
    o.energy_created =
        std::max(o.energy_created, (p.at("energy/balance") - balance0) / passed_through);
    const Vec3 res = budget.residual(), scale = budget.scale();
    for (int a = 0; a < (budget.all_axes() ? 3 : 1); ++a)
      o.momentum_residual = std::max(o.momentum_residual, std::abs(res[a]) / scale[a]);
    if (!std::isfinite(o.speed_over_bound + o.solid_volume_error + o.energy_created +
                       o.momentum_residual + o.min_alpha)) {
      o.status = fmt::format("non-finite invariant at t = {:g} s", sim.system().clock.time);
      return;
    }
    if (o.speed_over_bound > 1) return;  // a runaway only gets worse
  }
}

std::string verdict(const HardOutcome& o, const HardScene& hs) {
  if (o.speed_over_bound > 1) return "unbounded speed";
  if (hs.alpha_floor > 0 && o.min_alpha < hs.alpha_floor * (1 - 1e-12)) return "alpha below floor";
  if (o.solid_volume_error > kSolidTolerance) return "solid volume not kept";
  if (o.momentum_residual > kMomentumTolerance) return "momentum budget open";
  if (o.energy_created > kEnergyTolerance) return "energy created";
  return "holds";
}

// One check per invariant of a run at the paper's step; a run refused or stopped fails them all.
void check_invariants(CaseResult& r, const std::string& label, const HardScene& hs,
                      const HardOutcome& o) {
  const bool ran = o.status.rfind("refused", 0) != 0 && o.status.rfind("stopped", 0) != 0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto got = [&](double x) { return ran ? x : nan; };
  const std::string at = label + " at dt = 1e-6 s: ";
  r.checks.push_back({at + "largest grain speed / bound", got(o.speed_over_bound), 0, 1, false,
                      "initial speeds, lid, fall height, stored elastic energy"});
  if (hs.alpha_floor > 0)
    r.checks.push_back({at + "alpha below its floor (alpha_min - min alpha)",
                        got(std::max(0.0, hs.alpha_floor - o.min_alpha)), 0, 1e-12 * hs.alpha_floor,
                        false, "the void fraction's bound"});
  if (hs.fluid_density > 0)
    r.checks.push_back({at + "solid volume on the grid off by (relative)",
                        got(o.solid_volume_error), 0, kSolidTolerance, false,
                        "the grains' own volume"});
  r.checks.push_back({at + "momentum budget residual / momentum moved", got(o.momentum_residual), 0,
                      kMomentumTolerance, false,
                      "momentum conservation (gravity and wall impulses)"});
  r.checks.push_back({at + "energy created / energy passed through",
                      got(std::max(0.0, o.energy_created)), 0, kEnergyTolerance, false,
                      "energy balance of the energy probe"});
}

}  // namespace

long interval(double dt, double fluid_dt) {
  return std::max(1L, std::lround(fluid_dt / dt));
}

std::string run_section(double dt, double end_time, double fluid_dt) {
  return fmt::format("[run]\ndt = {:.17g}\ncoupling_interval = {}\nend_time = {:.17g}\n", dt,
                     interval(dt, fluid_dt), end_time);
}

HardOutcome run_hard(const HardScene& hs) {
  Timer timer;
  HardOutcome o;
  try {
    const auto reg = builtin_effects();
    std::vector<std::string> warnings;
    auto sim = build_simulation(parse_scene(hs.toml, "hard.toml", reg), reg, warnings);
    if (hs.adjust) hs.adjust(*sim);
    watch(*sim, hs, o);
    if (o.status.empty()) o.status = verdict(o, hs);
  } catch (const InputError& e) {
    o.status = "refused: " + e.problem();
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    o.status = "stopped: " + what.substr(0, what.find('\n'));
  }
  o.holds = o.status == "holds";
  o.wall_seconds = timer.seconds();
  return o;
}

void stability_scan(CaseResult& r, const std::vector<HardVariant>& variants, const Options& opt) {
  const std::vector<double> steps =
      opt.quick ? std::vector<double>{1e-6, 2e-6}
                : std::vector<double>{0.5e-6, 1e-6, 2e-6, 2.5e-6, 5e-6, 1e-5, 2e-5};
  Table t("DEM step scan",
          {"variant", "dt [s]", "fluid step [s]", "DEM steps per fluid step", "result",
           "speed / bound", "min alpha", "solid volume error", "momentum residual / moved",
           "energy created / passed through", "wall [s]"});
  double largest = std::numeric_limits<double>::infinity();
  for (const auto& v : variants) {
    double holds_up_to = 0;
    bool unbroken = true;  // every smaller step held
    for (double dt : steps) {
      if (v.expect != Expect::holds && dt != kPaperDt && (opt.quick || v.expect == Expect::refused))
        continue;
      const HardScene hs = v.at(dt);
      const HardOutcome o = run_hard(hs);
      const long n = interval(dt, hs.fluid_dt);
      t.add_row({v.label, dt, static_cast<double>(n) * dt, static_cast<long long>(n), o.status,
                 o.speed_over_bound, o.min_alpha, o.solid_volume_error, o.momentum_residual,
                 o.energy_created, o.wall_seconds});
      unbroken = unbroken && o.holds;
      if (unbroken) holds_up_to = dt;
      if (dt == kPaperDt && v.expect == Expect::refused)
        r.checks.push_back({v.label + ": refused when the scene is built (1: yes)",
                            o.status.rfind("refused", 0) == 0 ? 1.0 : 0.0, 1, 0, false,
                            "the scene's own check of the setting"});
      if (dt == kPaperDt && v.expect == Expect::holds) check_invariants(r, v.label, hs, o);
      if (!o.holds && dt > kPaperDt) break;  // larger steps only fail harder
    }
    if (v.expect == Expect::holds) largest = std::min(largest, holds_up_to);
  }
  r.tables.push_back(t);
  r.largest_stable_dt = std::isfinite(largest) ? largest : 0;
}

}  // namespace bedshear::verify
