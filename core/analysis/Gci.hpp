#pragma once
// Grid Convergence Index after Roache, in the procedure of Celik et al. (2008), "Procedure for
// estimation and reporting of uncertainty due to discretization in CFD applications",
// J. Fluids Eng. 130, 078001. Three solutions phi1 (fine), phi2, phi3 (coarse) with
// representative cell sizes h1 < h2 < h3:
//   eps21 = phi2 - phi1, eps32 = phi3 - phi2, s = sign(eps32 / eps21),
//   p = |ln|eps32/eps21| + ln((r21^p - s)/(r32^p - s))| / ln r21   (fixed-point iteration),
//   phi_ext = (r21^p phi1 - phi2)/(r21^p - 1),  GCI_fine = Fs |(phi1 - phi2)/phi1| / (r21^p - 1).
#include <string>
#include <vector>

namespace bedshear {

enum class GciStatus {
  Monotone,     // 0 < eps21/eps32 < 1: converging; the GCI is meaningful
  Oscillatory,  // eps21/eps32 < 0: bounded oscillation; the GCI is reported with that caveat
  Divergent,    // eps21/eps32 >= 1 or p below min_order: no converged value, no GCI
  Exact,        // the solutions agree to round-off
};

struct GciResult {
  GciStatus status = GciStatus::Divergent;
  double p = 0;           // apparent order
  double phi_ext = 0;     // Richardson-extrapolated value
  double e_a21 = 0;       // relative difference of the two finest solutions
  double e_ext21 = 0;     // relative error of phi1 against phi_ext
  double gci_fine = 0;    // GCI of the finest mesh (fraction, not percent)
  double gci_coarse = 0;  // GCI of the middle mesh against the coarsest
  double asymptotic = 0;  // GCI32 / (r21^p GCI21): near 1 inside the asymptotic range
  int iterations = 0;
  std::string message;  // why there is no GCI, for Divergent
};

struct GciOptions {
  double safety_factor = 1.25;
  double min_order = 0.5;  // an apparent order below this is taken as "not converging"
  int max_iterations = 200;
  double tolerance = 1e-12;
};

// h: cell sizes fine to coarse (h1 < h2 < h3); phi: the matching solutions.
GciResult gci(const double h[3], const double phi[3], const GciOptions& opt = {});

// Representative cell size of a mesh of n cells filling a measure v (area in 2-D, volume in 3-D):
// (v / n)^(1/dim).
double representative_size(double measure, double cells, int dim = 3);

std::string to_string(GciStatus s);

}  // namespace bedshear
