#pragma once
// LIGGGHTS (and LAMMPS) text dumps: `dump custom` of atoms and `dump local` of contacts. A file
// holds one or more frames, each
//   ITEM: TIMESTEP / step
//   ITEM: NUMBER OF ATOMS (or ENTRIES) / n
//   ITEM: BOX BOUNDS xx yy zz / lo hi (three lines; xx = pp periodic, ff fixed, ss/mm/fs...)
//   ITEM: ATOMS (or ENTRIES) name name ... / n rows of numbers
// Only parsing and checking here: what the columns mean is the importer's business.
#include <string>
#include <vector>

#include "common/Vec3.hpp"

namespace bedshear {

struct DumpFrame {
  std::string file;  // for messages
  int line = 0;      // line of the frame's ITEM: TIMESTEP
  long long step = 0;
  Vec3 box_lo, box_hi;
  bool periodic[3] = {false, false, false};
  std::vector<std::string> columns;  // names of the ITEM: ATOMS / ENTRIES header
  std::vector<double> values;        // rows x columns, row by row
  int first_row_line = 0;            // file line of row 0

  std::size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
  double at(std::size_t row, std::size_t col) const { return values[row * columns.size() + col]; }
  // Index of a column by name, or -1.
  int column(const std::string& name) const;
};

// Every frame of a dump file. Throws InputError naming the file and line (and column for a value
// that is not a finite number) for a header that is not LIGGGHTS's, a truncated frame, a row of
// the wrong length or a box that is not three lo < hi lines.
std::vector<DumpFrame> read_dump_file(const std::string& path);
// The same from text (tests, and read_dump_file once the file is read).
std::vector<DumpFrame> parse_dump(const std::string& text, const std::string& file);

}  // namespace bedshear
