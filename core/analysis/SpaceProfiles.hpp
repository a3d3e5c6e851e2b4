#pragma once
// x-y averages of one snapshot on z bins (the paper's overlined quantities), per group of
// grains: group 0 is every grain, group 1 + s species s.
//   phi(z)  = sum_i V_i(slab) / (A w)          exact volume of each sphere in the slab
//   V_x(z)  = sum_i V_i(slab) v_x,i / sum_i V_i(slab)   volume-weighted, on the same slabs
//   Z(z)    = grain-grain contacts / grains,   grains counted by their centre
//   F(z)    = mean fluid (F_fp) and contact (F_c) force of the grains with their centre in z
//   C_l(z)  = volume of the large species in the slab / solid volume in it
//   tau(z)  = sigma_xz, the contact shear stress across the plane z: the x force of the upper
//             grain on the lower one, summed over the grain-grain contacts whose centres lie on
//             both sides of the plane, over A (Cauchy's traction; the grains' inertia and the
//             liquid's own viscous stress are not in it)
// A = footprint of the box, w = bin width. Empty bins are NaN.
#include <array>
#include <string_view>
#include <vector>

#include "analysis/ContactEnds.hpp"
#include "analysis/ZBins.hpp"
#include "io/Snapshot.hpp"

namespace bedshear::analysis {

// The quantities averaged per group, in this order.
enum Quantity : int {
  kPhi,
  kVx,
  kCoordination,
  kFluidX,
  kFluidY,
  kFluidZ,
  kFluid,  // |F_fp| of the bin's mean vector
  kContactX,
  kContactY,
  kContactZ,
  kContact,  // |F_c| of the bin's mean vector
  kQuantities
};

struct QuantityInfo {
  std::string_view name, unit, doc;
};
const QuantityInfo& quantity_info(Quantity q);

using GroupProfile = std::array<std::vector<double>, kQuantities>;

struct SpaceProfiles {
  double time = 0;
  std::vector<GroupProfile> groups;   // [0] all grains, [1 + s] species s
  std::vector<double> concentration;  // C_l of species `large`; empty without one
  std::vector<double> shear_stress;   // Pa
};

// `large` is the species of C_l, or -1 for none. Forces are NaN when the snapshot has none.
SpaceProfiles space_profiles(const Snapshot& s, const ContactEnds& ends, const ZBins& bins,
                             int large);

}  // namespace bedshear::analysis
