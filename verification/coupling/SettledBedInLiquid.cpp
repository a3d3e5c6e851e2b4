// The paper's step 2 at a reduced size, through the same scene files and snapshot a user runs:
// the bed of cases/reduced (10 mean diameters deep: 2.54 cm^3 of large grains below 3.81 cm^3
// of small ones per 30 x 15 mm) settled dry, its last snapshot loaded with `from_snapshot` under
// the full liquid (Di Felice drag, pressure gradient, viscous force, virtual mass) with the lid
// at 106 mm/s from t = 0. Every fluid integrator (ark324 fixed and adaptive, euler) with the
// Gaussian and the divided kernel, at the paper's cell size (2.3 x 2.5 x 2 mm) and at half of
// it, at the paper's fluid step of 1e-4 s (100 DEM steps). Checks on every run: it
// completes, the solid volume on the grid and the liquid's mass residual stay at round-off, and
// the bound on alpha keeps each grain's weights to a bounded number of cells, and with the
// Gaussian kernel the liquid is no faster than the lid that drives it (the divided kernel's jets
// are its own, docs/coupling.md). One more run shows the cause: with the drag's return_flow =
// "lagged" the same bed blows up within a few ms. Reported: linear iterations per step, the
// liquid's largest speed, the bound's sweeps, and the cost per simulated second.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "common/Error.hpp"
#include "effects/Registry.hpp"
#include "io/RunOutput.hpp"
#include "io/Snapshot.hpp"
#include "scene/Build.hpp"
#include "scene/Fingerprint.hpp"
#include "scene/SceneReader.hpp"
#include "verification/Report.hpp"
#include "verification/Timer.hpp"

namespace bedshear::verify {

namespace {

constexpr const char* kGlass = R"(
[[materials]]
name = "glass"
density = 2500.0
youngs_modulus = 0.46e9
poisson_ratio = 0.245
restitution = 0.051
friction = 0.6
)";

constexpr double kLid = 0.106;  // m/s, the lid's velocity in the wet scene

struct Footprint {
  double lx, ly;
  int nx, ny;  // cells at the paper's size
};

// One generated batch of the paper's grains (Gaussian diameters, sigma 0.1 mm cut at 0.2 mm).
std::string generated_batch(const Footprint& fp, const char* species, double solid, double d,
                            double z_lo, double z_hi, int seed) {
  return fmt::format(R"(
[[grains]]
species = "{}"
material = "glass"
solid_volume = {}
diameter = {}
diameter_std = 1e-4
diameter_cut = 2e-4
region_lo = [0.0, 0.0, {}]
region_hi = [{}, {}, {}]
seed = {}
)",
                     species, solid, d, z_lo, fp.lx, fp.ly, z_hi, seed);
}

std::string dry_scene(const Footprint& fp, const std::string& folder) {
  const double scale = fp.lx * fp.ly / (0.03 * 0.015);
  return fmt::format(R"(
[domain]
size = [{}, {}, 0.07]
periodic_x = true
periodic_y = true
{}{}{}
[effects.gravity]
[effects.contacts]
[effects.walls]
[run]
dt = 1e-6
coupling_interval = 100
end_time = 0.35
[output]
folder = "{}"
snapshot_interval = 0.35
)",
                     fp.lx, fp.ly, kGlass,
                     generated_batch(fp, "large", 2.54e-6 * scale, 3e-3, 0.0, 0.027, 1),
                     generated_batch(fp, "small", 3.81e-6 * scale, 2e-3, 0.027, 0.07, 2), folder);
}

struct Config {
  std::string label, method, integrator, kernel;
  int refine;          // 1: the paper's cell size, 2: half of it
  int interval = 100;  // DEM steps per fluid step
  std::string return_flow = "implicit";
  bool blows_up = false;  // expected to stop with a numerical error (the lagged coupling)
  int coupling() const { return interval; }
};

std::string wet_scene(const Footprint& fp, const Config& c, const std::string& snapshot,
                      double t_end, const std::string& folder) {
  const std::string batch = R"(
[[grains]]
species = "{0}"
material = "glass"
from_snapshot = "{1}"
)";
  return fmt::format(R"(
[domain]
size = [{0}, {1}, 0.03]
periodic_x = true
periodic_y = true
lid = true
lid_velocity = [[0.0, {15}]]
{2}{3}{4}
[effects.gravity]
[effects.contacts]
[effects.walls]
[effects.fluid]
density = 931.0
viscosity = 0.651
cells = [{5}, {6}, {7}]
method = "{8}"
integrator = "{9}"
[effects.void_fraction]
kernel = "{10}"
[effects.drag]
law = "difelice"
return_flow = "{14}"
[effects.pressure_gradient]
[effects.viscous_force]
[effects.virtual_mass]
[run]
dt = 1e-6
coupling_interval = {13}
end_time = {11}
[output]
folder = "{12}"
snapshot_interval = {11}
timeseries_interval = {11}
)",
                     fp.lx, fp.ly, kGlass, fmt::format(fmt::runtime(batch), "large", snapshot),
                     fmt::format(fmt::runtime(batch), "small", snapshot), fp.nx * c.refine,
                     fp.ny * c.refine, 15 * c.refine, c.method, c.integrator, c.kernel, t_end,
                     folder, c.coupling(), c.return_flow, kLid);
}

// Runs a scene as `bedshear run` does, keeping the largest value of each probe.
std::map<std::string, double> run_scene(const std::string& text, const std::string& name,
                                        std::size_t& grains) {
  const EffectRegistry registry = builtin_effects();
  const Scene scene = parse_scene(text, name, registry);
  std::vector<std::string> warnings;
  auto sim = build_simulation(scene, registry, warnings);
  prepare_output_folder(scene.output.folder, name);
  RunOutput output(scene.output, scene_record(scene), *sim);
  struct Peaks final : Observer {
    std::map<std::string, double> max;
    void observe(const System& sys, const std::vector<std::unique_ptr<Effect>>& effects) override {
      std::map<std::string, double> p;
      for (const auto& e : effects) e->probe(sys, p);
      for (const auto& [k, v] : p) max[k] = std::max(max.count(k) ? max[k] : -HUGE_VAL, v);
    }
  } peaks;
  sim->run(scene.run.end_time, std::numeric_limits<long long>::max(), {&output, &peaks});
  grains = sim->system().grains.size();
  return peaks.max;
}

}  // namespace

CaseResult settled_bed_in_liquid(const Options& opt) {
  Timer timer;
  CaseResult r;
  r.name = "settled_bed_in_liquid";
  const Footprint fp = opt.quick ? Footprint{0.015, 0.0075, 6, 3} : Footprint{0.03, 0.015, 13, 6};
  // The lagged coupling of this bed stops after about 2 ms: 10 ms is five times that.
  const double t_end = opt.quick ? 0.01 : 0.05;
  r.summary = fmt::format(
      "The paper's step 2, reduced ({:g} x {:g} x 30 mm box): a bed settled dry for 0.35 s, "
      "loaded with from_snapshot under the full liquid with the lid at 106 mm/s, run for {:g} s "
      "with every fluid integrator and both kernels at the paper's cell size and at half of it. "
      "Checks: the run completes, solid volume and mass residual at round-off, bounded weights, "
      "with the Gaussian kernel a liquid no faster than the lid.",
      fp.lx * 1e3, fp.ly * 1e3, t_end);
  const std::filesystem::path dir =
      std::filesystem::path(opt.output_dir.empty() ? std::filesystem::temp_directory_path().string()
                                                   : opt.output_dir) /
      fmt::format("settled_bed_in_liquid_{}", opt.quick ? "quick" : "full");
  std::filesystem::remove_all(dir);
  std::size_t grains = 0;
  run_scene(dry_scene(fp, (dir / "dry").string()), "settled_bed_in_liquid (dry settle)", grains);
  const std::string snapshot = list_snapshots((dir / "dry").string()).back();

  const std::vector<Config> configs = {
      {"ark324 fixed", "ark324", "fixed", "gaussian", 1},
      {"ark324 adaptive", "ark324", "adaptive", "gaussian", 1},
      {"euler", "euler", "fixed", "gaussian", 1},
      {"ark324 fixed", "ark324", "fixed", "divided", 1},
      {"ark324 adaptive", "ark324", "adaptive", "divided", 1},
      {"euler", "euler", "fixed", "divided", 1},
      {"ark324 fixed", "ark324", "fixed", "gaussian", 2},
      {"ark324 adaptive", "ark324", "adaptive", "gaussian", 2},
      {"euler", "euler", "fixed", "gaussian", 2},
      {"ark324 fixed", "ark324", "fixed", "divided", 2},
      {"ark324 adaptive", "ark324", "adaptive", "divided", 2},
      {"euler", "euler", "fixed", "divided", 2},
      {"ark324 fixed, lagged return flow", "ark324", "fixed", "gaussian", 1, 100, "lagged", true},
  };
  Table t(fmt::format("{} grains under the liquid, lid 106 mm/s, {:g} s", grains, t_end),
          {"fluid integrator", "kernel", "cells", "fluid step [s]", "completed",
           "solid volume off by (relative)", "mass residual [1/s]", "linear its / step",
           "liquid's largest speed [m/s]", "bound sweeps", "weights / grain",
           "wall per simulated s [s]"});
  double worst_solid = 0, worst_mass = 0, worst_weights = 0, worst_speed = 0;
  long long failed = 0;
  for (std::size_t k = 0; k < configs.size(); ++k) {
    const Config& c = configs[k];
    const std::string cells =
        fmt::format("{}x{}x{}", fp.nx * c.refine, fp.ny * c.refine, 15 * c.refine);
    Timer run_timer;
    std::map<std::string, double> p;
    std::string done = "yes";
    try {
      std::size_t n = 0;
      p = run_scene(wet_scene(fp, c, snapshot, t_end, (dir / fmt::format("wet{}", k)).string()),
                    "settled_bed_in_liquid (" + c.label + ", " + c.kernel + ", " + cells + ")", n);
      if (c.blows_up) ++failed;
    } catch (const NumericalError& e) {
      done = (c.blows_up ? "stops, as expected: " : "no: ") + std::string(e.what()).substr(0, 90);
      if (!c.blows_up) ++failed;
    } catch (const std::exception& e) {
      done = std::string("no: ") + e.what();
      ++failed;
    }
    // A run that stopped has no state of the scheme: keep it out of the checks.
    if (c.blows_up || done != "yes") {
      t.add_row({c.label, c.kernel, cells, 1e-6 * c.coupling(), done, "-", "-", "-", "-", "-", "-",
                 run_timer.seconds() / t_end});
      continue;
    }
    const double wall = run_timer.seconds();
    const double fluid_dt = 1e-6 * c.coupling(), steps = t_end / fluid_dt;
    worst_solid = std::max(worst_solid, p["void_fraction/solid_volume_error"]);
    // The projection's conjugate gradients stop at 1e-13 of the right-hand side, which scales
    // with the liquid's velocity gradients: the residual is round-off against u_max / h_min.
    const double h_min =
        std::min({fp.lx / (fp.nx * c.refine), fp.ly / (fp.ny * c.refine), 0.03 / (15 * c.refine)});
    worst_mass =
        std::max(worst_mass, p["fluid/max_mass_residual"] / (p["fluid/max_velocity"] / h_min));
    worst_weights = std::max(worst_weights, p["void_fraction/bound_growth"]);
    if (c.kernel == "gaussian") worst_speed = std::max(worst_speed, p["fluid/max_velocity"] / kLid);
    t.add_row({c.label, c.kernel, cells, fluid_dt, done, p["void_fraction/solid_volume_error"],
               p["fluid/max_mass_residual"], p["fluid/sundials_linear_iterations"] / steps,
               p["fluid/max_velocity"], static_cast<long long>(p["void_fraction/bound_sweeps"]),
               p["void_fraction/weights_per_grain"], wall / t_end});
  }
  r.tables.push_back(t);
  std::filesystem::remove_all(dir);
  r.checks.push_back({"runs that did not end as expected", static_cast<double>(failed), 0, 0, false,
                      "a settled bed under the liquid is the normal state: every implicit "
                      "run completes, the lagged one stops"});
  r.checks.push_back({"largest solid volume error on the grid", worst_solid, 0, 1e-12, false,
                      "conservation of solid volume (round-off)"});
  r.checks.push_back({"largest mass residual / (u_max / h_min)", worst_mass, 0, 1e-11, false,
                      "discrete continuity at the projection's tolerance of 1e-13 (max against "
                      "2-norm over up to 1e4 cells: 1e-11)"});
  // In a settled bed the nearest free room of an over-full cell is one of its six face
  // neighbours, so the bound spreads a grain's share in it over at most seven cells.
  r.checks.push_back({"largest growth of the weights by the bound", worst_weights, 1, 6, false,
                      "bounded memory: each share reaches its cell and at most six neighbours"});
  // A viscous flow driven by a wall is no faster than the wall (maximum principle); grains
  // settling or sheared in it add speeds of mm/s.
  r.checks.push_back({"largest liquid speed over the lid's, Gaussian kernel", worst_speed, 0, 1,
                      false, "bounded speeds: the lid drives the liquid"});
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
