#pragma once
// Time averages with an error bar that accounts for the correlation between successive samples,
// by blocking (Flyvbjerg & Petersen, J. Chem. Phys. 91, 461, 1989): the series is averaged in
// pairs again and again; at each level the standard error of the mean is
//   s_m = sqrt( sum (x_b - mean)^2 / (m (m - 1)) )   over the m blocks of that level,
// which grows with the block size until the blocks are longer than the correlation time, then
// stays on a plateau. The error reported is the largest s_m over the levels with at least
// `min_blocks` blocks (the plateau, or its best lower bound when the series is too short to
// reach it). NaN samples (an empty bin) are left out.
#include <vector>

namespace bedshear::analysis {

struct MeanError {
  double mean = 0;
  double error = 0;    // standard error of the mean; NaN with fewer than 2 samples
  int samples = 0;     // finite samples averaged
  int block_size = 1;  // samples per block at the level of the reported error
};

MeanError block_average(const std::vector<double>& series, int min_blocks = 4);

// Mean and standard error of a few independent estimates (e.g. of contiguous time blocks).
MeanError independent_mean(const std::vector<double>& estimates);

}  // namespace bedshear::analysis
