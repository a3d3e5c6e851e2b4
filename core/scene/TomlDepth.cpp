#include "scene/TomlDepth.hpp"

#include <algorithm>
#include <vector>

namespace bedshear {

namespace {

// Scans TOML's four string forms and comments so that brackets inside them do not count.
class Scanner {
 public:
  explicit Scanner(std::string_view t) : t_(t) {}

  TomlDepth run() {
    TomlDepth deepest;
    std::vector<char> open;  // the brackets not yet closed
    bool in_key = true;      // between the start of a key and its '='
    std::size_t parts = 1;   // of the current dotted key: each one is a table level
    auto reach = [&](std::size_t d) {
      if (d > deepest.depth) deepest = {d, line_};
    };
    while (i_ < t_.size()) {
      const char c = t_[i_];
      if (c == '#') {
        skip_to_newline();
        continue;
      }
      if (c == '"' || c == '\'') {
        skip_string(c);
        continue;
      }
      if (c == '[' || c == '{') {
        open.push_back(c);
        reach(open.size());
      } else if ((c == ']' || c == '}') && !open.empty()) {
        open.pop_back();
      }
      if (c == '=') in_key = false;
      if (c == '.' && in_key) reach(++parts);
      if ((c == '\n' && open.empty()) || c == '{' ||
          (c == ',' && !open.empty() && open.back() == '{')) {
        in_key = true;
        parts = 1;
      }
      step();
    }
    return deepest;
  }

 private:
  void step() {
    if (t_[i_] == '\n') ++line_;
    ++i_;
  }
  bool at(std::string_view s) const { return t_.substr(i_, s.size()) == s; }
  void skip_to_newline() {
    while (i_ < t_.size() && t_[i_] != '\n') ++i_;
  }
  void skip_string(char q) {
    const bool basic = q == '"';
    const std::string_view triple = basic ? "\"\"\"" : "'''";
    if (at(triple)) {  // multi-line: ends at the next triple quote, plus up to two more quotes
      i_ += 3;
      while (i_ < t_.size() && !at(triple)) {
        if (basic && t_[i_] == '\\' && i_ + 1 < t_.size()) step();
        step();
      }
      i_ = std::min(t_.size(), i_ + 3);
      for (int k = 0; k < 2 && i_ < t_.size() && t_[i_] == q; ++k) ++i_;
      return;
    }
    ++i_;  // single-line: ends at the quote or, malformed, at the end of the line
    while (i_ < t_.size() && t_[i_] != q && t_[i_] != '\n') {
      if (basic && t_[i_] == '\\' && i_ + 1 < t_.size() && t_[i_ + 1] != '\n') ++i_;
      ++i_;
    }
    if (i_ < t_.size() && t_[i_] == q) ++i_;
  }

  std::string_view t_;
  std::size_t i_ = 0;
  std::size_t line_ = 1;
};

}  // namespace

TomlDepth toml_depth(std::string_view text) {
  return Scanner(text).run();
}

}  // namespace bedshear
