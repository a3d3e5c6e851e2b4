// Sizes are checked against the machine's memory before anything is allocated.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "common/Error.hpp"
#include "common/MemoryBudget.hpp"

using namespace bedshear;

TEST(MemoryBudget, BytesAreWrittenWithDecimalPrefixes) {
  EXPECT_EQ(format_bytes(512), "512 B");
  EXPECT_EQ(format_bytes(512e3), "512 kB");
  EXPECT_EQ(format_bytes(3.2e9), "3.2 GB");
}

TEST(MemoryBudget, SmallSizesPassAndImpossibleOnesAreRefusedAtTheKey) {
  EXPECT_NO_THROW(check_memory(1e3, "grains.count", "a thousand bytes", "fewer"));
  try {
    check_memory(std::numeric_limits<double>::infinity(), "grains.count", "1e400 grains",
                 "use fewer grains");
    FAIL() << "an infinite size passed";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("grains.count: 1e400 grains would need more memory than any machine has", 0),
              0u)
        << m;
    EXPECT_NE(m.find("remedy: use fewer grains"), std::string::npos) << m;
  }
}
