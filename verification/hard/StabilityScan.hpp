#pragma once
// The stability suite's common run: a hard scene at a DEM step dt, watched after every fluid step
// for the invariants a stable run keeps, and a scan of dt that reports the largest step at which
// all of them still hold.
//
// Invariants, each against an independent bound:
//  - finite: the time loop's state guard (every grain and the liquid finite, no grain through a
//    wall) and finite probes;
//  - bounded: no grain faster than what the box can give it, v0_max + U_lid + sqrt(2 g' H) +
//    sqrt(2 E_el,0 / m_min) (the initial speeds, the lid, a fall or rise over the whole height
//    under g' = g max(1, |rho_p - rho_f| / rho_p), and all the initially stored elastic energy in
//    the lightest grain), and alpha never below the void fraction's floor;
//  - solid volume: the grains' volume on the grid equals theirs to round-off (1e-12);
//  - momentum: the x-momentum of grains and liquid (every axis when dry) changes only by gravity
//    and the impulses of the walls and the lid, to round-off (1e-10 of the momentum that moved);
//  - energy not created: the energy probe's balance (kinetic + elastic + dissipated - work done)
//    does not grow by more than 1 % of the energy that passed through the grains.
#include <functional>
#include <string>
#include <vector>

#include "common/Vec3.hpp"
#include "verification/Report.hpp"

namespace bedshear {
class Simulation;
}

namespace bedshear::verify {

// A hard scene at one DEM step.
struct HardScene {
  std::string toml;                         // the scene (its [run] dt and coupling_interval set)
  double end_time = 0;                      // s
  double fluid_dt = 1e-4;                   // s, the paper's unless said
  std::function<void(Simulation&)> adjust;  // optional: change the built state before it starts
  Vec3 g{0, 0, -9.81};                      // gravity the scene applies (zero without it)
  double lid_speed = 0;                     // largest lid speed, m/s
  double fluid_density = 0;                 // 0 without the liquid
  double alpha_floor = 0;                   // the void fraction's alpha_min, 0 without it
};

// What a variant is expected to do: hold (its invariants are the case's checks at the paper's
// step, and it sets the largest step that holds), be shown only (a limit the table reports,
// run at the paper's step in the quick variant), or be refused when the scene is built.
enum class Expect { holds, reported, refused };

// One variant of a case: its label and its scene at a DEM step.
struct HardVariant {
  std::string label;
  std::function<HardScene(double dt)> at;
  Expect expect = Expect::holds;
};

struct HardOutcome {
  bool holds = false;
  std::string status;           // "holds", or which invariant failed, or why the run stopped
  double speed_over_bound = 0;  // largest grain speed / the bound
  double min_alpha = 1;         // lowest alpha on the grid (1 without the liquid)
  double solid_volume_error = 0;
  double momentum_residual = 0;  // / the momentum that moved
  double energy_created = 0;     // largest growth of the balance / the energy that passed through
  double wall_seconds = 0;
};

HardOutcome run_hard(const HardScene& scene);

// Runs every variant at each step of the scan (quick: the paper's 1e-6 s and 2e-6 s; full: 0.5 to
// 20 us, upwards from the paper's step until a step fails), each at its own fluid step where dt
// divides it. Fills `r` with the scan table, one check per invariant at the paper's step and the
// largest step at which every variant expected to hold held.
void stability_scan(CaseResult& r, const std::vector<HardVariant>& variants, const Options& opt);

// DEM steps per fluid step (at least one).
long interval(double dt, double fluid_dt);

// A scene's [run] section at the DEM step dt with fluid steps of fluid_dt.
std::string run_section(double dt, double end_time, double fluid_dt = 1e-4);

}  // namespace bedshear::verify
