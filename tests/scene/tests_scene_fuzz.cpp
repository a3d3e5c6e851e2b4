// Mutation test of the scene reader, seeded with the scenes of cases/: every mutated text either
// reads or ends in one InputError: no other exception, no crash, no hang. Bounded in time
// (BEDSHEAR_FUZZ_SECONDS, default 10 s) and deterministic in the inputs it tries (fixed seed).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/Error.hpp"
#include "effects/Registry.hpp"
#include "scene/SceneReader.hpp"

using namespace bedshear;

namespace {

std::vector<std::string> seeds() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(BEDSHEAR_CASES_DIR))
    if (e.path().extension() == ".toml") {
      std::ifstream in(e.path());
      std::ostringstream s;
      s << in.rdbuf();
      out.push_back(s.str());
    }
  std::sort(out.begin(), out.end());
  return out;
}

// Tokens that reach the reader's corners: nesting, quoting, numbers at the limits of types.
const std::vector<std::string> kTokens = {"[",
                                          "]",
                                          "[[",
                                          "]]",
                                          "{",
                                          "}",
                                          "=",
                                          ",",
                                          ".",
                                          "\"",
                                          "'",
                                          "\"\"\"",
                                          "'''",
                                          "#",
                                          "\n",
                                          "\\",
                                          "0",
                                          "-0",
                                          "1e-30",
                                          "1e308",
                                          "-1e308",
                                          "1e300",
                                          "5e-324",
                                          "nan",
                                          "inf",
                                          "-inf",
                                          "+nan",
                                          "2147483648",
                                          "4294967297",
                                          "9223372036854775807",
                                          "99999999999999999999",
                                          "0x7fffffff",
                                          "true",
                                          "\"\"",
                                          "[]",
                                          "{}",
                                          "[[1, 2], [3]]",
                                          "1979-05-27T07:32:00Z",
                                          "a.b.c",
                                          "count",
                                          "diameter_cut",
                                          "coupling_interval",
                                          "cells",
                                          "[effects.drag]",
                                          "[[grains]]",
                                          "[run]"};

std::string mutate(std::string s, std::mt19937_64& rng) {
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int k = 0; k < edits; ++k) {
    const std::size_t at = s.empty() ? 0 : rng() % (s.size() + 1);
    switch (rng() % 5) {
      case 0:  // delete a stretch
        s.erase(at, rng() % 40);
        break;
      case 1:  // insert a token
        s.insert(at, kTokens[rng() % kTokens.size()]);
        break;
      case 2:  // overwrite a byte with any byte
        if (at < s.size()) s[at] = static_cast<char>(rng() % 256);
        break;
      case 3: {  // repeat a stretch (duplicate keys, tables, brackets)
        const std::string piece = s.substr(at, rng() % 80);
        s.insert(at, piece);
        break;
      }
      default: {  // replace a number by a token
        const std::size_t d = s.find_first_of("0123456789", at);
        if (d != std::string::npos) {
          const std::size_t e = s.find_first_not_of("0123456789.e-+_", d);
          s.replace(d, (e == std::string::npos ? s.size() : e) - d,
                    kTokens[rng() % kTokens.size()]);
        }
      }
    }
  }
  return s;
}

double budget_seconds() {
  const char* v = std::getenv("BEDSHEAR_FUZZ_SECONDS");
  return v ? std::atof(v) : 10.0;
}

}  // namespace

TEST(SceneFuzz, MutatedCasesReadOrGiveOneInputError) {
  const auto base = seeds();
  ASSERT_GE(base.size(), 3u);
  const auto reg = builtin_effects();
  for (const auto& s : base) EXPECT_NO_THROW(parse_scene(s, "case.toml", reg));

  std::mt19937_64 rng(20241113);
  const auto start = std::chrono::steady_clock::now();
  const double budget = budget_seconds();
  long long tried = 0, refused = 0;
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < budget) {
    const std::string text = mutate(base[rng() % base.size()], rng);
    ++tried;
    try {
      parse_scene(text, "mutant.toml", reg);
    } catch (const InputError& e) {
      ++refused;
      EXPECT_NE(std::string(e.what()).find("mutant.toml"), std::string::npos) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what() << "\n--- input ---\n" << text;
      break;
    }
  }
  std::cout << "scene fuzz: " << tried << " mutants, " << refused << " refused\n";
  EXPECT_GT(tried, 100);
}
