#pragma once
// A text as the inside of a JSON string: its quotes and backslashes escaped (the commands'
// --json output holds paths and messages, no control characters).
#include <string>

namespace bedshear::app {

inline std::string json_escaped(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out;
}

}  // namespace bedshear::app
