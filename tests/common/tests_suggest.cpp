// "Did you mean": the closest candidate by edit distance (case-insensitive), none when far.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/Suggest.hpp"

using namespace bedshear;

TEST(Suggest, ClosestCandidateWithinTheEditDistance) {
  const std::vector<std::string> keys{"viscosity", "density", "cells", "z_stretch"};
  EXPECT_EQ(closest_match("viscosty", keys), "viscosity");  // one deletion
  EXPECT_EQ(closest_match("DENSITY", keys), "density");     // case does not count
  EXPECT_EQ(closest_match("cels", keys), "cells");
  EXPECT_EQ(closest_match("temperature", keys), "");  // nothing close
  EXPECT_EQ(did_you_mean("cels", keys), ", did you mean 'cells'?");
  EXPECT_EQ(did_you_mean("temperature", keys), "");
}
