#pragma once
// Gidaspow (1994), "Multiphase Flow and Fluidization", Academic Press, as CFDEMcoupling writes it
// (GidaspowDrag, switching void fraction 0.8, sphericity 1): Ergun (1952) in dense beds and
// Wen & Yu (1966) in dilute ones. Per unit grain volume, with phi = 1 - alpha:
//   alpha > 0.8:  Re = rho d alpha |u - v| / mu,
//                 beta_p = (3/4) Cd rho alpha |u - v| / (d alpha^2.65),
//                 Cd = 24 / Re (1 + 0.15 Re^0.687);
//   alpha <= 0.8: beta_p = 150 phi mu / (alpha d^2) + 1.75 rho |u - v| / d;
//   K = V_p beta_p.                 (-> 3 pi mu d at alpha = 1, Re = 0)
// The law jumps at alpha = 0.8, as the original does.
#include <cmath>
#include <numbers>

#include "coupling/DragLaw.hpp"

namespace bedshear {

class DragGidaspow1994 final : public DragLaw {
 public:
  std::string_view name() const override { return "gidaspow"; }
  double coefficient(const DragInput& in) const override {
    const double a = in.alpha, d = in.d;
    double beta_p;
    if (a > 0.8) {
      const double re = in.rho * d * a * in.slip / in.mu;
      // Cd |u - v| = 24 mu / (rho d alpha) (1 + 0.15 Re^0.687), finite at zero slip.
      const double cd_slip = 24 * in.mu / (in.rho * d * a) * (1 + 0.15 * std::pow(re, 0.687));
      beta_p = 0.75 * in.rho * a * cd_slip / (d * std::pow(a, 2.65));
    } else {
      beta_p = 150 * (1 - a) * in.mu / (a * d * d) + 1.75 * in.rho * in.slip / d;
    }
    return std::numbers::pi / 6 * d * d * d * beta_p;
  }
};

}  // namespace bedshear
