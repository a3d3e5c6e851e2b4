// Every scene shipped in cases/ reads: a typo in a case file fails here, not in a user's run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "effects/Registry.hpp"
#include "scene/SceneReader.hpp"

using namespace bedshear;

TEST(Cases, EveryShippedSceneReads) {
  const auto reg = builtin_effects();
  int n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(BEDSHEAR_CASES_DIR)) {
    if (e.path().extension() != ".toml") continue;
    std::ifstream in(e.path());
    std::ostringstream text;
    text << in.rdbuf();
    EXPECT_NO_THROW(parse_scene(text.str(), e.path().string(), reg)) << e.path();
    ++n;
  }
  EXPECT_GE(n, 11);  // dry_settle, paper: settle + 4 lid speeds, reduced: settle + 4
}
