#pragma once
// The bed's rheology from time-averaged profiles (the paper's section 3, Houssais et al. 2016):
//   shear rate   gamma_dot(z) = d<V_x>/dz                 central differences between bins
//   strain       <eps>(z)     = gamma_dot(z) T            accumulated over the window T
//   confinement  P_p(z)       = (rho_p - rho_f) g [ c d + int_z^top <phi> dz' ]
//                               with c = V_s / (A_cont d) = 0.1 (Houssais et al.), the integral
//                               from the bin centre up (half the bin itself, then every bin above)
//   viscous number   I_v      = eta gamma_dot / P_p
//   effective viscosity eta_eff = tau / gamma_dot, tau the contact shear stress of the slab
// Bins where a neighbour is missing are NaN.
#include <vector>

#include "analysis/ZBins.hpp"

namespace bedshear::analysis {

struct RheologyInputs {
  double grain_density = 0;    // rho_p, kg/m^3
  double fluid_density = 0;    // rho_f, kg/m^3
  double viscosity = 0;        // eta, Pa s
  double gravity = 9.81;       // |g|, m/s^2
  double diameter = 0;         // d, m
  double duration = 0;         // T, s
  double contact_ratio = 0.1;  // c = V_s / (A_cont d)
};

struct Rheology {
  std::vector<double> shear_rate, strain, confinement, viscous_number, effective_viscosity;
};

Rheology rheology(const ZBins& bins, const std::vector<double>& phi, const std::vector<double>& vx,
                  const std::vector<double>& shear_stress, const RheologyInputs& in);

}  // namespace bedshear::analysis
