#pragma once
// The choices of `bedshear analyze` where the paper leaves one open, each a parameter (their
// meaning in docs/analysis.md), and the physical constants of the run it reads from the scene.
#include <limits>
#include <string>
#include <vector>

#include "sim/Domain.hpp"

namespace bedshear::analysis {

struct AnalysisOptions {
  double from = -std::numeric_limits<double>::infinity();  // s: the window of snapshots
  double to = std::numeric_limits<double>::infinity();     // s
  double bin_width = 0.25;                                 // z bin width, in d
  double contact_ratio = 0.1;      // V_s / (A_cont d) of the confinement P_p
  double saturation_window = 1.0;  // d: running mean that gives phi_sat
  int kink_points = 3;             // least bins on each side of the two log-linear fits
  double creep_from = 1.0;         // d above the floor: bottom of the kink fits and of F_ref
  double force_threshold = 0.2;    // z_f: relative departure of <|F_fp|> from F_ref
  double surface_band = 1.0;       // d: band about z_s whose <V_x> is u_surf
  double tail = 1.0 / 6;           // last fraction of the window for the final <C_l>
  int blocks = 5;                  // contiguous blocks for the error of derived quantities
  int min_blocks = 4;              // least blocks of a blocking level (time averages)
  int tracked = 3;                 // large grains followed per starting layer
  int angle_bins = 36;             // contact-angle histogram bins over 360 deg
  double theta_critical = 0.1;     // theta_c
  std::string large_species;       // "" : the species of the larger mean diameter
};

// Throws InputError naming the option (`--key`) and its valid range.
void validate(const AnalysisOptions& o);

// What analyze needs of the run that the snapshots do not hold, from its scene.
struct RunPhysics {
  double fluid_density = 0;             // kg/m^3
  double viscosity = 0;                 // Pa s
  double gravity = 9.81;                // |g|, m/s^2
  std::vector<double> species_density;  // kg/m^3, by species index
  bool periodic_x = true;               // contact angles take the minimum image in x
  bool lid = false;                     // the top is a moving lid
  LidSchedule lid_schedule;
  // The liquid's x force on the lid over time (time series wall_force/lid/liquid_x, with
  // [probes.wall_force]); empty when the run did not record it.
  std::vector<double> lid_force_time, lid_force_x;  // s, N
};

}  // namespace bedshear::analysis
