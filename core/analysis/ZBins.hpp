#pragma once
// Horizontal slabs of equal width stacked from `lo`: the z bins every profile lives on.
#include <algorithm>
#include <cmath>

#include "analysis/SlabVolume.hpp"

namespace bedshear::analysis {

struct ZBins {
  double lo = 0;     // m, bottom of the first bin
  double width = 0;  // m
  int count = 0;

  // Bins of `width` from lo up to at least hi (the last bin may reach above hi).
  static ZBins covering(double lo, double hi, double width) {
    return {lo, width, std::max(1, static_cast<int>(std::ceil((hi - lo) / width - 1e-9)))};
  }
  double edge(int k) const { return lo + k * width; }
  double centre(int k) const { return lo + (k + 0.5) * width; }
  // The bin holding z, or -1 outside.
  int index(double z) const {
    const double f = std::floor((z - lo) / width);
    return f < 0 || f >= count ? -1 : static_cast<int>(f);
  }
  // Calls f(k, volume) for every bin the sphere (centre height zc, radius r) reaches, with the
  // exact volume of the sphere inside it.
  template <class F>
  void for_each_slab(double zc, double r, F&& f) const {
    const int k0 = std::max(0, static_cast<int>(std::floor((zc - r - lo) / width)));
    const int k1 = std::min(count - 1, static_cast<int>(std::floor((zc + r - lo) / width)));
    for (int k = k0; k <= k1; ++k) f(k, sphere_slab_volume(zc, r, edge(k), edge(k + 1)));
  }
};

}  // namespace bedshear::analysis
