#pragma once
// Ambient occlusion from neighbouring spheres, for the lit shading: each neighbour j seen from
// sphere i at distance d along u_j covers a solid-angle weight s_j = (r_j / d)^2, and the
// occlusion of a surface point with normal n, sum_j s_j max(0, n . u_j), is kept to first order
// in spherical harmonics: S/4 + (n . A)/2 with S = sum s_j and A = sum s_j u_j. Grains buried
// among others darken, contacts get a soft crease, tops facing open space stay bright.
// Computed on the CPU per layer (only what is drawn occludes), O(N) with a hash grid.
#include <vector>

#include "render/DrawList.hpp"

namespace bedshear::render {

void neighbour_occlusion(std::vector<SphereInstance>& spheres);

}  // namespace bedshear::render
