#include "interop/LiggghtsDump.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/Error.hpp"

namespace bedshear {

int DumpFrame::column(const std::string& name) const {
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == name) return static_cast<int>(k);
  return -1;
}

namespace {

constexpr const char* kRemedy =
    "give a text dump of LIGGGHTS's `dump custom` (atoms) or `dump local` (contacts), "
    "complete (a run killed while writing cuts the last frame short: remove that frame)";

// The text line by line, with 1-based line numbers for messages.
class Lines {
 public:
  Lines(const std::string& text, std::string file) : in_(text), file_(std::move(file)) {}
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  // The next line, which must exist: the frame is truncated otherwise.
  std::string expect(const std::string& what) {
    std::string line;
    if (!next(line))
      throw InputError(file_,
                       fmt::format("the file ends after line {} where {} was due "
                                   "(truncated frame)",
                                   number_, what),
                       kRemedy);
    return line;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("{}:{}", file_, number_), what, kRemedy);
  }
  int number() const { return number_; }
  bool at_end() { return in_.peek() == std::char_traits<char>::eof(); }

 private:
  std::istringstream in_;
  std::string file_;
  int number_ = 0;
};

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> w;
  std::istringstream in(s);
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// A finite number, or an error naming line and column.
double number(const std::string& word, Lines& lines, const std::string& column) {
  double v = 0;
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data(), end, v);
  if (ec != std::errc() || ptr != end)
    lines.fail(fmt::format("column '{}' holds '{}', not a number", column, word));
  if (!std::isfinite(v))
    lines.fail(
        fmt::format("column '{}' holds {}, not a finite number (the run had blown up "
                    "by then?)",
                    column, word));
  return v;
}

long long count(const std::string& line, Lines& lines, const std::string& what) {
  const auto w = words(line);
  long long n = -1;
  if (w.size() == 1) {
    const auto [ptr, ec] = std::from_chars(w[0].data(), w[0].data() + w[0].size(), n);
    if (ec != std::errc() || ptr != w[0].data() + w[0].size()) n = -1;
  }
  if (n < 0) lines.fail(fmt::format("'{}' is not {} (a whole number >= 0)", line, what));
  return n;
}

void read_box(DumpFrame& f, const std::string& header, Lines& lines) {
  // "ITEM: BOX BOUNDS pp pp ff" (triclinic boxes add "xy xz yz" and a third number per line).
  const auto w = words(header);
  if (w.size() != 6)
    lines.fail("the box is not orthogonal ('" + header +
               "'): only orthogonal boxes map to bedshear's box");
  for (int a = 0; a < 3; ++a) {
    f.periodic[a] = w[3 + a] == "pp";
    const auto b = words(lines.expect("a line of the box bounds"));
    if (b.size() != 2) lines.fail("a box bound line must hold two numbers, lo and hi");
    f.box_lo[a] = number(b[0], lines, "box lo");
    f.box_hi[a] = number(b[1], lines, "box hi");
    if (!(f.box_lo[a] < f.box_hi[a])) lines.fail("box hi is not above box lo");
  }
}

void read_rows(DumpFrame& f, long long n, Lines& lines) {
  // Reserved for a frame of up to 2^20 rows, grown beyond: the count is the file's word, and a
  // file that claims more rows than it holds ends in "truncated" below, not in an allocation.
  constexpr long long kReservedRows = 1LL << 20;
  f.values.reserve(static_cast<std::size_t>(std::min(n, kReservedRows)) * f.columns.size());
  for (long long r = 0; r < n; ++r) {
    const std::string line =
        lines.expect(fmt::format("row {} of {} of the frame of timestep {}", r + 1, n, f.step));
    if (r == 0) f.first_row_line = lines.number();
    if (starts_with(line, "ITEM:"))
      lines.fail(fmt::format("the frame of timestep {} ends after {} of its {} rows (truncated)",
                             f.step, r, n));
    const auto w = words(line);
    if (w.size() < f.columns.size() && lines.at_end())
      lines.fail(
          fmt::format("the file ends inside row {} of {} of the frame of timestep {} "
                      "({} of its {} values; truncated)",
                      r + 1, n, f.step, w.size(), f.columns.size()));
    if (w.size() != f.columns.size())
      lines.fail(fmt::format("a row of {} values under a header of {} columns", w.size(),
                             f.columns.size()));
    for (std::size_t c = 0; c < w.size(); ++c)
      f.values.push_back(number(w[c], lines, f.columns[c]));
  }
}

}  // namespace

std::vector<DumpFrame> parse_dump(const std::string& text, const std::string& file) {
  std::vector<DumpFrame> frames;
  Lines lines(text, file);
  std::string line;
  while (lines.next(line)) {
    if (words(line).empty()) continue;
    if (line != "ITEM: TIMESTEP")
      lines.fail("expected 'ITEM: TIMESTEP' (the start of a frame), found '" + line + "'");
    DumpFrame f;
    f.file = file;
    f.line = lines.number();
    f.step = count(lines.expect("the timestep"), lines, "a timestep");
    const std::string n_item = lines.expect("ITEM: NUMBER OF ATOMS");
    if (n_item != "ITEM: NUMBER OF ATOMS" && n_item != "ITEM: NUMBER OF ENTRIES")
      lines.fail("expected 'ITEM: NUMBER OF ATOMS' or '... ENTRIES', found '" + n_item + "'");
    const long long n = count(lines.expect("the number of rows"), lines, "a number of rows");
    const std::string box = lines.expect("ITEM: BOX BOUNDS");
    if (!starts_with(box, "ITEM: BOX BOUNDS"))
      lines.fail("expected 'ITEM: BOX BOUNDS', found '" + box + "'");
    read_box(f, box, lines);
    const std::string header = lines.expect("ITEM: ATOMS or ITEM: ENTRIES");
    auto w = words(header);
    if (w.size() < 3 || w[0] != "ITEM:" || (w[1] != "ATOMS" && w[1] != "ENTRIES"))
      lines.fail("expected 'ITEM: ATOMS name ...' or 'ITEM: ENTRIES name ...', found '" + header +
                 "'");
    f.columns.assign(w.begin() + 2, w.end());
    read_rows(f, n, lines);
    frames.push_back(std::move(f));
  }
  if (frames.empty()) throw InputError(file, "no frame (no 'ITEM: TIMESTEP' line)", kRemedy);
  return frames;
}

std::vector<DumpFrame> read_dump_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the dump file", "check the path");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_dump(ss.str(), path);
}

}  // namespace bedshear
