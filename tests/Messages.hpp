#pragma once
// Error messages in tests: what a call throws, and whether a message says something.
#include <string>

#include "common/Error.hpp"

namespace bedshear::test {

// The message of the E that f() throws, or "" when it throws none.
template <class E = InputError, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

inline bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace bedshear::test
