#pragma once
// Normal damping of the Hertz contact from the coefficient of restitution e.
//
// Kept tensile force (LIGGGHTS `limitForce off`): beta = ln e / sqrt(ln^2 e + pi^2) (Tsuji et al.
// 1992, as in LIGGGHTS) gives the requested e exactly.
// Clipped normal force (F_n >= 0): the same beta gives too large an e (0.051 -> 0.214), so beta is
// calibrated. In the scaled variables d = d0 s, t = (d0/v) tau, d0 = (m* v^2 / K)^(2/5),
// K = 4/3 E* sqrt(R*), the damped Hertz impact is
//   s'' = -(s^(3/2) + c s^(1/4) s'),  c = -sqrt(5) beta,  s(0) = 0, s'(0) = 1,
// independent of speed, material and size. The rebound ends when s = 0 (kept) or when the force
// first reaches zero (clipped; the grain then flies free), and e = -s' there. A GSL root finder
// (Brent) on beta solves e_clipped(beta) = e once per requested e.
namespace bedshear {

// beta of the kept-force mapping; e in (0, 1]. beta = 0 for e = 1.
double restitution_beta(double e);

// Restitution of the scaled impact with damping `beta`, with the force kept or clipped, integrated
// with GSL's rk8pd to a relative 1e-10 and the end of contact located by bisection.
double impact_restitution(double beta, bool clipped);

// beta for which impact_restitution(beta, clipped) == e (to 1e-10 in e). For kept forces this is
// restitution_beta(e). Throws InputError when e cannot be reached.
double calibrated_beta(double e, bool clipped);

}  // namespace bedshear
