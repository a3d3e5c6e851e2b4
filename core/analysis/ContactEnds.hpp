#pragma once
// The grains at the two ends of each contact of a snapshot, as rows of its grain arrays, and the
// number of grain-grain contacts of each grain (a wall contact is no neighbour: the
// coordination number counts grains).
#include <vector>

#include "io/Snapshot.hpp"

namespace bedshear::analysis {

struct ContactEnds {
  std::vector<int> row_i, row_j;  // row of grain i and j of contact k; row_j = -1 for a wall
  std::vector<int> per_grain;     // grain-grain contacts of each grain
};

ContactEnds contact_ends(const Snapshot& s);

}  // namespace bedshear::analysis
