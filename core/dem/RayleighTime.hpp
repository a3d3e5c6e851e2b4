#pragma once
// Time-step bounds of explicit DEM.
//
// Rayleigh time of a sphere (Li, Xu & Thornton 2005, as LIGGGHTS's check/timestep/gran):
//   T_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766),  G = E / (2 (1 + nu)).
// Stability of velocity Verlet on a damped Hertz impact: at the deepest overlap of an impact at
// speed v, d_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), the tangent stiffness is
// S_n = 2 E* sqrt(R* d_max), omega = sqrt(S_n / m*), and a damped oscillator with damping ratio
// zeta = damp / 2 (damp = -2 sqrt(5/6) beta) is stable for omega dt < 2 (sqrt(1 + zeta^2) - zeta).
#include <cmath>
#include <numbers>

#include "grains/Material.hpp"

namespace bedshear {

inline double rayleigh_time(double radius, double density, const Material& m) {
  const double G = m.youngs_modulus / (2 * (1 + m.poisson_ratio));
  return std::numbers::pi * radius * std::sqrt(density / G) / (0.1631 * m.poisson_ratio + 0.8766);
}

inline double hertz_max_overlap(double E_star, double r_eff, double m_eff, double v) {
  return std::pow(15 * m_eff * v * v / (16 * E_star * std::sqrt(r_eff)), 0.4);
}

inline double hertz_stable_step(double E_star, double r_eff, double m_eff, double damp, double v) {
  const double d = hertz_max_overlap(E_star, r_eff, m_eff, v);
  const double omega = std::sqrt(2 * E_star * std::sqrt(r_eff * d) / m_eff);
  const double zeta = 0.5 * damp;
  return 2 / omega * (std::sqrt(1 + zeta * zeta) - zeta);
}

}  // namespace bedshear
