#pragma once
// Koch & Hill (2001), "Inertial effects in suspension and porous-media flows", Annu. Rev. Fluid
// Mech. 33, 619-647, as CFDEMcoupling writes it (KochHillDrag, after van Buijtenen et al. 2011,
// whose Re uses the diameter, hence the factor 1/2 on F3). With phi = 1 - alpha:
//   F0 = (1 + 3 sqrt(phi/2) + (135/64) phi ln phi + 16.14 phi)
//        / (1 + 0.681 phi - 8.48 phi^2 + 8.16 phi^3)           for phi < 0.4,
//   F0 = 10 phi / alpha^3                                          otherwise,
//   F3 = 0.0673 + 0.212 phi + 0.0232 / alpha^5,
//   Re = rho d alpha |u - v| / mu,   F = alpha (F0 + F3 Re / 2),
//   K = V_p 18 mu alpha F / d^2.        (-> 3 pi mu d at alpha = 1, Re = 0)
#include <algorithm>
#include <cmath>
#include <numbers>

#include "coupling/DragLaw.hpp"

namespace bedshear {

class DragKochHill2001 final : public DragLaw {
 public:
  std::string_view name() const override { return "kochhill"; }
  double coefficient(const DragInput& in) const override {
    const double a = in.alpha;
    const double phi = std::clamp(1 - a, 1e-12, 1 - 1e-12);
    const double f0 =
        phi < 0.4 ? (1 + 3 * std::sqrt(phi / 2) + 135.0 / 64 * phi * std::log(phi) + 16.14 * phi) /
                        (1 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi)
                  : 10 * phi / (a * a * a);
    const double f3 = 0.0673 + 0.212 * phi + 0.0232 / std::pow(a, 5);
    const double re = in.rho * in.d * a * in.slip / in.mu;
    const double f = a * (f0 + 0.5 * f3 * re);
    const double vp = std::numbers::pi / 6 * in.d * in.d * in.d;
    return vp * 18 * in.mu * a * f / (in.d * in.d);
  }
};

}  // namespace bedshear
