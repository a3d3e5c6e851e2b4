#pragma once
// Beetstra, van der Hoef & Kuipers (2007), "Drag force of intermediate Reynolds number flow past
// mono- and bidisperse arrays of spheres", AIChE J. 53, 489-501 (lattice-Boltzmann fit), in the
// form OpenFOAM uses. With phi = 1 - alpha and Re = rho d alpha |u - v| / mu (superficial):
//   F0 = 10 phi / alpha^2 + alpha^2 (1 + 1.5 sqrt(phi)),
//   F1 = 0.413 Re / (24 alpha^2) (1/alpha + 3 alpha phi + 8.4 Re^-0.343)
//        / (1 + 10^(3 phi) Re^(-(1 + 4 phi)/2)),
//   K = 3 pi mu d alpha (F0 + F1).      (-> 3 pi mu d at alpha = 1, Re = 0)
#include <cmath>
#include <numbers>

#include "coupling/DragLaw.hpp"

namespace bedshear {

class DragBeetstra2007 final : public DragLaw {
 public:
  std::string_view name() const override { return "beetstra"; }
  double coefficient(const DragInput& in) const override {
    const double a = in.alpha, phi = 1 - a;
    const double re = in.rho * in.d * a * in.slip / in.mu;
    const double f0 = 10 * phi / (a * a) + a * a * (1 + 1.5 * std::sqrt(phi));
    double f1 = 0;
    if (re > 0)
      f1 = 0.413 * re / (24 * a * a) * (1 / a + 3 * a * phi + 8.4 * std::pow(re, -0.343)) /
           (1 + std::pow(10.0, 3 * phi) * std::pow(re, -(1 + 4 * phi) / 2));
    return 3 * std::numbers::pi * in.mu * in.d * a * (f0 + f1);
  }
};

}  // namespace bedshear
