#pragma once
// The materials of the DEM verification cases.
#include "grains/Material.hpp"

namespace bedshear::verify {

// The paper's glass: E = 0.46 GPa, nu = 0.245, rho = 2500 kg/m^3 (Gonzalez & Franklin 2024).
inline Material paper_glass(double e = 1.0) {
  Material m;
  m.name = "glass";
  m.density = 2500;
  m.youngs_modulus = 0.46e9;
  m.poisson_ratio = 0.245;
  m.restitution = e;
  m.friction = 0.6;
  return m;
}

// A stiff material: aluminium, E = 70 GPa, nu = 0.33, rho = 2700 kg/m^3.
inline Material aluminium(double e = 1.0) {
  Material m;
  m.name = "aluminium";
  m.density = 2700;
  m.youngs_modulus = 70e9;
  m.poisson_ratio = 0.33;
  m.restitution = e;
  m.friction = 0.6;
  return m;
}

}  // namespace bedshear::verify
