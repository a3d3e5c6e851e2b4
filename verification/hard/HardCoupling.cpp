// The stability suite's coupled cases, each under the paper's liquid (931 kg/m^3, 0.651 Pa s) with
// every fluid force of its coupled runs (Di Felice drag, pressure gradient, viscous force,
// virtual mass): the drag-stiff dense bed, the impulsive re-suspension, alpha held at its floor,
// cells smaller than a third of a grain, and grains lighter than the liquid.
#include <fmt/format.h>

#include "verification/Timer.hpp"
#include "verification/hard/HardScenes.hpp"
#include "verification/hard/StabilityScan.hpp"

namespace bedshear::verify {

namespace {

constexpr double kRhoF = 931;

HardScene bed(double dt, double lid, double end_time, const std::string& void_fraction,
              double alpha_floor, double fluid_dt = 1e-4, double height = 0.016) {
  hard::DenseBed b;
  b.height = height;
  HardScene hs;
  hs.end_time = end_time;
  hs.fluid_dt = fluid_dt;
  hs.lid_speed = lid;
  hs.fluid_density = kRhoF;
  hs.alpha_floor = alpha_floor;
  hs.toml = b.scene(lid, void_fraction) + run_section(dt, end_time, fluid_dt);
  return hs;
}

CaseResult bed_case(const std::string& name, const std::string& summary,
                    const std::vector<HardVariant>& variants, const Options& opt) {
  Timer timer;
  CaseResult r;
  r.name = name;
  r.summary = summary;
  stability_scan(r, variants, opt);
  r.wall_seconds = timer.seconds();
  return r;
}

// A few 3 mm grains of density rho in a box periodic in x and y, at rest at mid-height and one on
// the floor, in cells of `cell` m.
HardScene few_grains(double dt, double rho, double cell, int n_xy, int n_z,
                     const std::string& kernel) {
  HardScene hs;
  hs.end_time = 0.01;
  hs.fluid_density = kRhoF;
  hs.alpha_floor = 0.3;
  const double w = n_xy * cell, h = n_z * cell;
  const std::vector<Vec3> x{{0.3 * w, 0.3 * w, 0.0015},
                            {0.3 * w, 0.7 * w, 0.5 * h},
                            {0.7 * w, 0.3 * w, 0.5 * h + 0.001},
                            {0.7 * w, 0.7 * w, 0.5 * h - 0.001}};
  hs.toml = hard::box(w, h) + hard::glass(0.051, rho) + hard::grains(x, 3e-3) +
            "\n[effects.gravity]\n" + hard::dry_effects() +
            hard::liquid(fmt::format("[{0}, {0}, {1}]", n_xy, n_z),
                         fmt::format("kernel = \"{}\"", kernel)) +
            run_section(dt, hs.end_time);
  return hs;
}

}  // namespace

// The dense bed at the paper's fluid step and at half of it, and, shown, with the return flow
// lagged at the paper's step.
std::vector<HardVariant> dense_bed(double lid, double height = 0.016) {
  const double end_time = 0.01;
  return {{"fluid step 1e-4 s (paper)",
           [=](double dt) {
             return bed(dt, lid, end_time, "kernel = \"divided\"", 0.3, 1e-4, height);
           }},
          {"fluid step 5e-5 s",
           [=](double dt) {
             return bed(dt, lid, end_time, "kernel = \"divided\"", 0.3, 5e-5, height);
           }},
          {"fluid step 1e-4 s, return flow lagged",
           [=](double dt) {
             HardScene hs = bed(dt, lid, end_time, "kernel = \"divided\"", 0.3, 1e-4, height);
             const std::string drag = "[effects.drag]\n";
             hs.toml.replace(hs.toml.find(drag), drag.size(), drag + "return_flow = \"lagged\"\n");
             return hs;
           },
           Expect::reported}};
}

constexpr const char* kPressureLimit =
    " With the drag's return_flow = \"lagged\" this bed is not stable at the paper's fluid step "
    "of 1e-4 s: a disturbance grows by about 1.7 per fluid step until a grain leaves at metres "
    "per second within 2 ms (the table's 'return flow lagged' rows). The bed is not yet a contact "
    "network (its lattice leaves 0.04 mm between neighbours), so nothing but the liquid resists "
    "a grain moving into its neighbours' pores, and the pressure the liquid builds as it is "
    "squeezed out reaches the grains a fluid step late. The implicit return flow (the default) "
    "gives the grains that answer at once: the checks are at 1e-4 and 5e-5 s.";

CaseResult hard_stiff_drag(const Options& opt) {
  return bed_case("hard_stiff_drag",
                  std::string("Stiff drag in a dense bed: 54 grains of 2 mm at packing 0.64 "
                              "(alpha 0.36) on the floor under 8 mm of liquid, lid at the "
                              "paper's 106 mm/s, cells of the paper's size (2.36 x 2.36 x 2 "
                              "mm), divided kernel, every fluid force, 10 ms. The liquid takes "
                              "the drag implicitly over each fluid step, the grains at their "
                              "current velocity in each DEM step.") +
                      kPressureLimit,
                  dense_bed(0.106), opt);
}

CaseResult hard_resuspension(const Options& opt) {
  return bed_case("hard_resuspension",
                  std::string("The impulsive re-suspension: the dense bed of hard_stiff_drag "
                              "under a film of 2.1 mm (box 10 mm high) with the lid started "
                              "impulsively at 534 mm/s (the paper's pre-suspension, theta = 1.5) "
                              "at t = 0, for 10 ms: the shear front crosses the film "
                              "(h^2 / nu = 6 ms) and drags the bed's top layer.") +
                      kPressureLimit,
                  dense_bed(0.534, 0.010), opt);
}

CaseResult hard_alpha_floor(const Options& opt) {
  return bed_case(
      "hard_alpha_floor",
      "Alpha at its floor: the dense bed of hard_stiff_drag (mean alpha 0.36 in the bed) with "
      "alpha_min = 0.45, so that every bed cell sits on the floor and the bound moves the excess "
      "solid volume upwards into the liquid, lid at 106 mm/s, divided and centre kernels, 10 ms.",
      {{"divided",
        [](double dt) {
          return bed(dt, 0.106, 0.01, "kernel = \"divided\"\nalpha_min = 0.45", 0.45);
        }},
       {"centre",
        [](double dt) {
          return bed(dt, 0.106, 0.01, "kernel = \"centre\"\nalpha_min = 0.45", 0.45);
        }}},
      opt);
}

CaseResult hard_small_cells(const Options& opt) {
  return bed_case(
      "hard_small_cells",
      "Cells smaller than a third of a grain: four 3 mm glass grains (one on the floor, three "
      "settling from mid-height) in cells of 0.9 mm (0.3 d; 8 x 8 x 16 cells), 10 ms, Gaussian "
      "kernel: a grain covers dozens of cells and alpha must stay bounded. The divided kernel runs "
      "too (the scene is built with a warning: one satellite point crossing a face changes alpha "
      "by 0.67, which the liquid's continuity turns into jets); it must stay bounded as well.",
      {{"divided", [](double dt) { return few_grains(dt, 2500, 0.0009, 8, 16, "divided"); }},
       {"gaussian", [](double dt) { return few_grains(dt, 2500, 0.0009, 8, 16, "gaussian"); }}},
      opt);
}

CaseResult hard_light_grains(const Options& opt) {
  return bed_case(
      "hard_light_grains",
      "Light grains rho_p < rho_f under virtual mass: four 3 mm grains of 465 kg/m^3 (half the "
      "liquid's density) rising from rest in cells of 3 mm (4 x 4 x 8), Gaussian kernel, 10 ms. "
      "The virtual mass (C rho_f V_p = the grain's own mass) is taken implicitly through the "
      "added mass; taken explicitly it would be unstable for rho_p < C rho_f.",
      {{"rho_p = rho_f / 2",
        [](double dt) { return few_grains(dt, 465.5, 0.003, 4, 8, "gaussian"); }}},
      opt);
}

}  // namespace bedshear::verify
