#pragma once
// How deeply a TOML text nests arrays, inline tables and dotted keys, found without parsing it:
// the parser recurses once per bracket, so a file of 10 000 '[' would overflow the stack before
// it could report anything, and a key of 300 000 dots takes it minutes. The scene reader
// refuses texts deeper than kMaxTomlDepth up front.
#include <cstddef>
#include <string_view>

namespace bedshear {

// A scene needs three levels at most (rows of a table inside an array); 32 leaves room.
inline constexpr std::size_t kMaxTomlDepth = 32;

struct TomlDepth {
  std::size_t depth = 0;  // deepest nesting of '[' and '{' (outside strings and comments), or
                          // most parts of one dotted key
  std::size_t line = 0;   // 1-based line where it is first reached
};

TomlDepth toml_depth(std::string_view text);

}  // namespace bedshear
