#pragma once
// The Shields number of the run, as the paper defines it:
//   theta = eta gamma_dot_f / ((rho_p - rho_f) g d),   gamma_dot_f = (U_lid - <u_p,surf>) / h_f
// h_f = H - z_s the liquid film above the bed surface (H the lid's height), <u_p,surf> the
// grains' velocity at the surface. theta_lid is the same with the lid alone (u_surf = 0).
namespace bedshear::analysis {

struct ShieldsInputs {
  double viscosity = 0;         // eta, Pa s
  double grain_density = 0;     // rho_p
  double fluid_density = 0;     // rho_f
  double gravity = 9.81;        // |g|
  double diameter = 0;          // d, m
  double lid_velocity = 0;      // U_lid, m/s
  double lid_height = 0;        // H, m
  double surface_height = 0;    // z_s, m
  double surface_velocity = 0;  // <u_p,surf>, m/s
};

struct Shields {
  double film = 0;        // h_f, m
  double shear_rate = 0;  // gamma_dot_f, 1/s
  double theta = 0;
  double theta_lid = 0;
};

inline Shields shields_number(const ShieldsInputs& in) {
  Shields s;
  s.film = in.lid_height - in.surface_height;
  s.shear_rate = (in.lid_velocity - in.surface_velocity) / s.film;
  const double scale = (in.grain_density - in.fluid_density) * in.gravity * in.diameter;
  s.theta = in.viscosity * s.shear_rate / scale;
  s.theta_lid = in.viscosity * in.lid_velocity / s.film / scale;
  return s;
}

}  // namespace bedshear::analysis
