#pragma once
// The fluid's fields sampled at the grains after a fluid step, all in one pass over the weights.
// The effects that take a field from the liquid each ask for theirs (the drag u_exchange, the
// pressure gradient grad_p, the viscous force div_tau, the virtual mass dudt); each sample reads
// the same 12-byte entries of every grain, so the first request of a step samples every field
// asked for so far and the others are served from that pass. A sample is a pure function of the
// weights and of the field, and each field takes the same additions in the same order as
// GrainWeights::sample alone: the bits do not depend on which effect asks first, or how many ask.
#include <cstdint>
#include <vector>

#include "common/Vec3.hpp"
#include "coupling/GrainWeights.hpp"
#include "mesh/FluidField.hpp"

namespace bedshear {

class GrainSamples {
 public:
  using Field = std::vector<Vec3> FluidField::*;
  // fluid.*field sampled at every grain with `w` (weights of version `weights_version`).
  // Recomputed, with every field asked for so far, unless the weights are the same version and
  // the field holds the same bytes as when it was last sampled.
  const std::vector<Vec3>& at(const GrainWeights& w, std::uint64_t weights_version,
                              const FluidField& fluid, Field field);

  // The plain per-field pass: the reference the fused pass must match bit for bit.
  static void sample_each(const GrainWeights& w,
                          const std::vector<const std::vector<Vec3>*>& fields,
                          std::vector<std::vector<Vec3>>& out);
  // Up to four fields per pass over the entries.
  static void sample_fused(const GrainWeights& w,
                           const std::vector<const std::vector<Vec3>*>& fields,
                           std::vector<std::vector<Vec3>>& out);

 private:
  std::vector<Field> fields_;
  std::vector<std::vector<Vec3>> sources_;  // each field's bytes when sampled
  std::vector<std::vector<Vec3>> values_;   // at the grains
  std::uint64_t version_ = 0;
  bool valid_ = false;
};

}  // namespace bedshear
