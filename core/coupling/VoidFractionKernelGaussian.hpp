#pragma once
// A smooth, mesh-independent void fraction: each grain's volume is spread with a Gaussian
// filter kernel g(r) = exp(-r^2 / (2 s^2)) / (2 pi s^2)^(3/2), as in the volume filtering of
// Capecelatro & Desjardins (2013), "An Euler-Lagrange strategy for simulating particle-laden
// flows", J. Comput. Phys. 238, 1-31. The width s is a multiple of the grain diameter, so the
// field does not change with the mesh once cells are smaller than s.
//
// The Gaussian is separable, so a cell's weight is the product of three 1-D cell integrals,
// 0.5 [erf((b - x0)/(sqrt2 s)) - erf((a - x0)/(sqrt2 s))], exact on any (stretched) grid. The
// kernel is cut at 3 s; it wraps across periodic sides and is mirrored at walls (the part beyond
// a wall folds back inside, as for a no-penetration image), and each 1-D factor is then
// normalised to sum 1, so nothing is lost and the weights of a grain sum to 1 to round-off.
#include "coupling/VoidFractionKernel.hpp"

namespace bedshear {

class VoidFractionKernelGaussian final : public VoidFractionKernel {
 public:
  // width: the standard deviation s in grain diameters; cutoff: where the kernel is cut, in s.
  explicit VoidFractionKernelGaussian(double width = 0.5, double cutoff = 3.0)
      : width_(width), cutoff_(cutoff) {}
  std::string_view name() const override { return "gaussian"; }
  void weights(const Grid& grid, const GrainSet& g, GrainWeights& out) const override;

  // The 1-D weights along one axis with cell faces `faces` (size n + 1): appends (cell, weight)
  // with weights summing to 1; the kernel is cut at x0 -+ cut.
  static void weights_1d(const std::vector<double>& faces, bool periodic, double x0, double s,
                         double cut, std::vector<int>& cells, std::vector<double>& w);
  // The same with a scratch `acc` of one entry per cell, all zero (and left so), and with
  // `edge` = erf(cut / (sqrt2 s)) given: at an end of the cut that no wall or periodic side
  // clips, the erf is that constant instead of an evaluation at xc -+ cut, whose argument
  // differs from it only by the rounding of xc -+ cut (a relative 1e-15 at most, and each 1-D
  // factor is normalised). Two of the n + 1 erfs of a grain's n cells, per axis.
  static void weights_1d(const std::vector<double>& faces, bool periodic, double x0, double s,
                         double cut, double edge, std::vector<double>& acc, std::vector<int>& cells,
                         std::vector<double>& w);
  // erf at the cut, for a cut at `cutoff` standard deviations.
  static double edge_erf(double cutoff);

 private:
  double width_;
  double cutoff_;
};

}  // namespace bedshear
