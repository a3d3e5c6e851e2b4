// The stability suite's dry cases: heavy damping at high impact speed with either end of the
// tensile force, initial overlaps twice those a scene accepts, and grains pressed against the lid
// moving at the re-suspension speed.
#include <fmt/format.h>

#include "sim/Simulation.hpp"
#include "verification/Timer.hpp"
#include "verification/hard/HardScenes.hpp"
#include "verification/hard/StabilityScan.hpp"

namespace bedshear::verify {

namespace {

// 18 grains of 2 mm thrown at up to 534 mm/s per component (the re-suspension lid speed, the
// fastest thing in the paper's box) in a 12 mm box periodic in x and y, floor and a fixed lid,
// e = 0.051.
HardScene damping_scene(double dt, const std::string& tensile) {
  const auto x = hard::lattice({0.002, 0.002, 0.003}, 0.004, 3, 3, 2);
  HardScene hs;
  hs.end_time = 0.005;
  const std::string keys = fmt::format("tensile = \"{}\"\nmax_impact_speed = 2.0\n", tensile);
  hs.toml = hard::box(0.012, 0.012) + hard::glass(0.051) +
            hard::grains(x, 2e-3, hard::random_velocities(18, 0.534, 7)) + "\n[effects.gravity]\n" +
            hard::dry_effects(keys) + run_section(dt, hs.end_time);
  return hs;
}

CaseResult damping(const std::string& tensile, const Options& opt) {
  Timer timer;
  CaseResult r;
  r.name = "hard_damping_" + tensile;
  r.summary = fmt::format(
      "Heavy damping (e = 0.051) at high impact speed, the end-of-contact attraction {}: 18 "
      "grains of 2 mm thrown at up to 534 mm/s per component (the re-suspension lid speed) "
      "against each other, the floor and a fixed lid for 5 ms, gravity on. The damping force, "
      "growing as delta^(1/4) against the elastic force's delta^(3/2), dominates early in each "
      "impact: a step that is too long overshoots it and creates energy.",
      tensile == "kept" ? "kept (LIGGGHTS's default; e exact)"
                        : "clipped at zero (damping calibrated for the requested e)");
  stability_scan(r, {{tensile, [tensile](double dt) { return damping_scene(dt, tensile); }}}, opt);
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace

CaseResult hard_damping_kept(const Options& opt) {
  return damping("kept", opt);
}
CaseResult hard_damping_clipped(const Options& opt) {
  return damping("clipped", opt);
}

// A 4 x 4 x 3 lattice of 2 mm grains 1.8 mm apart and 0.8 mm above the floor: overlaps of 20 %
// of the radius with every neighbour and the floor, twice what a scene accepts, so the scene
// places them 2.4 mm apart and they are pushed together before the first step (as a state from
// another code or a restart could be).
CaseResult hard_overlap(const Options& opt) {
  Timer timer;
  CaseResult r;
  r.name = "hard_overlap";
  r.summary =
      "Initial overlaps of 20 % of a radius: 48 grains of 2 mm on a lattice 1.8 mm apart, the "
      "lowest layer 0.8 mm above the floor, e = 0.051, gravity, 5 ms. The stored elastic energy "
      "(8/15 E* sqrt(R*) delta^2.5 = 1.7 mJ per pair, 8000 times a grain's weight times its "
      "diameter) is released within a few contact "
      "times; the grains may not leave faster than that energy allows.";
  auto at = [](double dt) {
    const Vec3 lo{0.0064, 0.0064, 0.0010};
    HardScene hs;
    hs.end_time = 0.005;
    hs.toml = hard::box(0.02, 0.02) + hard::glass(0.051) +
              hard::grains(hard::lattice(lo, 0.0024, 4, 4, 3), 2e-3) + "\n[effects.gravity]\n" +
              hard::dry_effects("max_impact_speed = 3.0\n") + run_section(dt, hs.end_time);
    hs.adjust = [lo](Simulation& sim) {
      const Vec3 lo_new{lo.x + 0.0009, lo.y + 0.0009, 0.0008};
      for (Vec3& x : sim.system().grains.position) x = lo_new + 0.75 * (x - lo);
    };
    return hs;
  };
  stability_scan(r, {{"20 % overlaps", at}}, opt);
  r.wall_seconds = timer.seconds();
  return r;
}

// Four 2 mm grains pressed against the lid moving at the re-suspension speed 534 mm/s by gravity
// pointing up; they are accelerated by the lid's friction until they roll (v = 2/7 U).
CaseResult hard_lid(const Options& opt) {
  Timer timer;
  CaseResult r;
  r.name = "hard_lid";
  r.summary =
      "Grains pressed against the moving lid: four 2 mm grains touching the lid of a 12 mm box "
      "(periodic x and y) with gravity +9.81 m/s^2 pressing them up and the lid moving at the "
      "re-suspension speed 534 mm/s from t = 0, for 20 ms of sliding: the lid's friction does "
      "work on them (energy/work_lid) and gives them momentum (wall_force/lid/impulse_x).";
  auto at = [](double dt) {
    HardScene hs;
    hs.end_time = 0.02;
    hs.g = {0, 0, 9.81};
    hs.lid_speed = 0.534;
    const std::vector<Vec3> x{
        {0.003, 0.003, 0.011}, {0.009, 0.003, 0.011}, {0.003, 0.009, 0.011}, {0.009, 0.009, 0.011}};
    hs.toml = hard::box(0.012, 0.012, 0.534) + hard::glass(0.051) + hard::grains(x, 2e-3) +
              "\n[effects.gravity]\ng = [0.0, 0.0, 9.81]\n" + hard::dry_effects() +
              run_section(dt, hs.end_time);
    return hs;
  };
  stability_scan(r, {{"pressed against the lid", at}}, opt);
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
