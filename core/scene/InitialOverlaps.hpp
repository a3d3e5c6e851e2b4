#pragma once
// A scene's starting grains must be placeable: two grains at one centre (also through a
// periodic side, x = 0 and x = L) give NaN contact normals, and a large overlap with a grain or
// a wall is released as a shot (a 99 % overlap leaves at metres per second). Overlaps above
// kMaxInitialOverlap of the smaller radius are refused when the scene is built.
#include <string>

#include "sim/System.hpp"

namespace bedshear {

inline constexpr double kMaxInitialOverlap = 0.1;

// Throws InputError at `where` naming the two grains (or the grain and the wall) and the
// overlap. Pairs are checked when `contacts` is set, walls when `walls` is. Sweeps along z
// (never periodic): O(N log N + pairs near).
void check_initial_overlaps(const System& sys, bool contacts, bool walls, const std::string& where);

}  // namespace bedshear
