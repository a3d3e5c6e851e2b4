#pragma once
// Di Felice (1994), "The voidage function for fluid-particle interaction systems",
// Int. J. Multiphase Flow 20, 153-159, as CFDEMcoupling writes it (DiFeliceDrag, model A):
//   Re = rho d alpha |u - v| / mu,   Cd = (0.63 + 4.8 / sqrt(Re))^2,
//   chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2),
//   K = (1/8) Cd rho pi d^2 alpha^(2 - chi) |u - v|.
// At Re -> 0 it tends to K = 2.88 pi mu d alpha^(1 - chi): 0.96 of Stokes at alpha = 1
// (4.8^2 / 24 = 0.96). Cd |u - v| is evaluated in a form finite at zero slip.
#include <cmath>
#include <numbers>

#include "coupling/DragLaw.hpp"

namespace bedshear {

class DragDiFelice1994 final : public DragLaw {
 public:
  std::string_view name() const override { return "difelice"; }
  double coefficient(const DragInput& in) const override {
    // Cd |u - v| = (0.63 sqrt|u - v| + 4.8 sqrt(mu / (rho d alpha)))^2 has no 1/Re singularity.
    const double nu_l = in.mu / (in.rho * in.d * in.alpha);  // |u - v| / Re, m/s
    const double cd_slip = std::pow(0.63 * std::sqrt(in.slip) + 4.8 * std::sqrt(nu_l), 2);
    // chi at zero slip: log10 Re -> -inf, the exponential vanishes, chi = 3.7.
    const double re = in.slip / nu_l;
    const double chi =
        re > 0 ? 3.7 - 0.65 * std::exp(-0.5 * std::pow(1.5 - std::log10(re), 2)) : 3.7;
    return 0.125 * cd_slip * in.rho * std::numbers::pi * in.d * in.d * std::pow(in.alpha, 2 - chi);
  }
};

}  // namespace bedshear
