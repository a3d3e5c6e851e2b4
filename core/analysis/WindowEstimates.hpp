#pragma once
// What the mean profiles of a time window give: phi_sat and z_s, the kink z_c, z_f, the
// rheology profiles and the Shields number. The same function serves the whole window (the
// values reported) and each contiguous block of it (their spread is the error bar).
#include <vector>

#include "analysis/AnalysisOptions.hpp"
#include "analysis/BedLevels.hpp"
#include "analysis/Rheology.hpp"
#include "analysis/Shields.hpp"
#include "analysis/ZBins.hpp"

namespace bedshear::analysis {

struct BedConstants {
  double diameter = 0;       // d, m: the solid-volume-weighted mean diameter
  double grain_density = 0;  // rho_p, kg/m^3 (volume-weighted over the grains)
  double fluid_density = 0, viscosity = 0, gravity = 9.81;
  double floor = 0;       // m, bottom of the box
  double lid_height = 0;  // H, m, top of the box
};

struct WindowProfiles {
  std::vector<double> phi, vx, shear_stress, fluid_force;  // all grains; fluid_force = <|F_fp|>
  double lid_velocity = 0;                                 // mean over the window, m/s
  double duration = 0;                                     // s
};

struct WindowEstimates {
  double phi_sat = 0, z_s = 0, z_f = 0, surface_velocity = 0;
  Kink kink;
  Rheology rheology;
  Shields shields;
};

WindowEstimates estimate_window(const ZBins& bins, const WindowProfiles& p, const BedConstants& c,
                                const AnalysisOptions& o);

}  // namespace bedshear::analysis
