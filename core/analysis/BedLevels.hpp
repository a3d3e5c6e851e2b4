#pragma once
// The three heights that split a sheared bed (the paper's section 3), each from a time-averaged
// profile on z bins; NaN when the profile does not show it.
//   z_s, the bed surface: where <phi> falls through phi_sat / 2, found from the top down and
//        interpolated linearly between bin centres. phi_sat, the saturated (packed) fraction, is
//        the largest running mean of <phi> over `window` bins (the plateau of the packed bed,
//        not a single layering peak next to the floor).
//   z_c, the creep-bedload transition (the kink of <V_x>): ln <V_x> is fitted by two straight
//        lines, one below and one above a split bin, over the bins between z_lo and z_hi where
//        V_x > 0; the split with the smallest total squared residual wins (each side at least
//        `min_points` bins), and z_c is where the two lines cross (kept inside the bins of the
//        two fits). For V_x = exp of a broken line, z_c is the break to round-off.
//   z_f, where <F_fp> leaves its creep-layer value: F_ref is the mean of <|F_fp|> over the bins
//        with centres in [z_lo, z_hi] (the creep layer); scanning up from z_hi, z_f is where
//        |F - F_ref| first reaches `threshold` F_ref, interpolated linearly (at the top bin of
//        the creep range when that bin itself departs by the threshold: z_f >= that bin).
#include <vector>

#include "analysis/ZBins.hpp"

namespace bedshear::analysis {

double saturated_fraction(const std::vector<double>& phi, int window);
double surface_height(const ZBins& bins, const std::vector<double>& phi, double phi_sat);

struct Kink {
  double z = 0;                             // m; NaN when not found
  double slope_below = 0, slope_above = 0;  // d ln V_x / dz of the two fits, 1/m
};
Kink kink_height(const ZBins& bins, const std::vector<double>& vx, double z_lo, double z_hi,
                 int min_points);

double departure_height(const ZBins& bins, const std::vector<double>& f, double z_lo, double z_hi,
                        double threshold);

}  // namespace bedshear::analysis
