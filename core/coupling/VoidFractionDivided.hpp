#pragma once
// CFDEM's `divided` void fraction (Goniva et al. 2012, Particuology 10, 582; CFDEMcoupling
// dividedVoidFraction): the sphere is cut into 29 parts of equal volume, each carried by a
// satellite point: the centre, and 14 points on each of two shells of radius 0.623926 R and
// 0.917902 R (the 6 axis directions and the 8 directions theta, zeta in {pi/4, 3pi/4, ...}).
// Each point gives V/29 to the cell that holds it. As in CFDEM, a point outside the domain
// through a wall gives its share to the centre cell; across a periodic side it wraps.
#include "coupling/VoidFractionKernel.hpp"

namespace bedshear {

class VoidFractionDivided final : public VoidFractionKernel {
 public:
  std::string_view name() const override { return "divided"; }
  void weights(const Grid& grid, const GrainSet& g, GrainWeights& out) const override;

  // The 29 offsets of a unit sphere (radius 1), centre first.
  static const std::vector<Vec3>& unit_offsets();
};

}  // namespace bedshear
