#pragma once
// The grains' storage order that keeps neighbours near in memory: grains sorted by the Morton
// (Z-order) index of their cell in a grid of cells `cell` wide (the neighbour list's cut-off,
// 2 r_max + skin), grains of one cell by id. Morton, G. M. (1966), "A computer oriented geodetic
// data base and a new technique in file sequencing", IBM: the index interleaves the bits of the
// cell coordinates (x lowest), so that cells near in space are mostly near in the order along
// all three axes, not along x alone as in a row-major order.
//
// Why: a contact reads the data of both grains. In the order grains are generated (at random
// places) grain j of a pair is anywhere in memory, and once the per-grain data of a bed outgrow
// the cache each pair waits for memory. Sorted, the partners of a grain lie within a few rows.
//
// The order is a function of positions and ids alone (not of the previous order), so a run and
// its restart sort alike, and the same scene gives the same bits.
#include "grains/GrainSet.hpp"
#include "grains/Permutation.hpp"
#include "sim/Domain.hpp"

namespace bedshear {

// The permutation into spatial order; empty when the grains are in that order already.
Permutation spatial_order(const GrainSet& g, const Domain& d, double cell);

// The Morton index of cell (x, y, z), each coordinate below 2^21.
std::uint64_t morton_index(std::uint32_t x, std::uint32_t y, std::uint32_t z);

}  // namespace bedshear
