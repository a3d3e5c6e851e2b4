#pragma once
// The degree of segregation of Jing et al. (J. Fluid Mech. 2017), as the paper uses it:
//   alpha(t) = (1 - (z_small - z_large)_t / (z_small - z_large)_t0) / 2
// z_small, z_large the centre-of-volume heights of the two species (their centres of mass for
// grains of one material); 0 at t0, 1 for a perfect segregation (the separation reversed).
// Its rise is fitted by a saturating exponential
//   alpha(t) = A (1 - exp(-(t - t0) / tau))
// by least squares: for each tau, A is linear (A = sum a f / sum f^2, f = 1 - exp(-(t-t0)/tau));
// tau minimises the residual over a log-spaced scan refined by golden sections. The standard
// errors come from s^2 (J^T J)^-1 at the optimum, s^2 = residual / (n - 2). An optimum at the
// scan's end (tau 100 times the window: alpha still rising linearly; or a tenth of the shortest
// interval: a step) is the scan's bound, not a measurement, and is refused. The initial slope
// alpha = s (t - t0), least squares through the origin (alpha(t0) = 0 by definition), is given
// in any case: it is what a window short against tau measures.
#include <string>
#include <vector>

#include "io/Snapshot.hpp"

namespace bedshear::analysis {

// Centre-of-volume height of the grains of `species`; NaN without any.
double species_height(const Snapshot& s, int species);

double segregation_degree(double separation, double separation0);

struct ExponentialFit {
  bool ok = false;
  std::string message;  // why not, when !ok
  double amplitude = 0, amplitude_error = 0;
  double time_constant = 0, time_constant_error = 0;  // s
  double rms = 0;                                     // residual rms
  double initial_slope = 0;                           // 1/s, s of alpha = s (t - t0)
};

// t[0] is t0. Needs 3 points or more with a rise.
ExponentialFit fit_saturating_exponential(const std::vector<double>& t,
                                          const std::vector<double>& a);

}  // namespace bedshear::analysis
