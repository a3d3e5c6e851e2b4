#pragma once
// What a verification case returns: tables (printed and written to the report), checks (a value
// against an independent reference with a stated tolerance) and the wall time it took.
#include <string>
#include <variant>
#include <vector>

namespace bedshear::verify {

using Cell = std::variant<double, long long, std::string>;

class Table {
 public:
  Table(std::string title, std::vector<std::string> columns)
      : title_(std::move(title)), columns_(std::move(columns)) {}
  void add_row(std::vector<Cell> row) { rows_.push_back(std::move(row)); }
  const std::string& title() const { return title_; }
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::vector<Cell>>& rows() const { return rows_; }
  std::string text() const;      // aligned columns for the terminal
  std::string markdown() const;  // for docs and the report

 private:
  std::string title_;
  std::vector<std::string> columns_;  // "name [unit]"
  std::vector<std::vector<Cell>> rows_;
};

// A measured value against a reference: passes when |value - reference| <= tolerance, with the
// tolerance absolute, or relative to |reference| when `relative`.
struct Check {
  std::string what;
  double value = 0;
  double reference = 0;
  double tolerance = 0;
  bool relative = true;
  std::string reference_source;  // "Hertz theory", "series solution", "Celik et al. 2008", ...
  bool passed() const;
  double error() const;  // in the tolerance's sense (relative or absolute)
};

struct CaseResult {
  std::string name;
  std::string summary;  // one paragraph: what was compared with what
  std::vector<Table> tables;
  std::vector<Check> checks;
  double wall_seconds = 0;
  double largest_stable_dt = 0;  // stability cases: the largest DEM step at which all held, s
  bool passed() const;
  std::string text() const;
};

struct Options {
  bool quick = false;      // fewer resolutions (for the test suite); the full study otherwise
  std::string output_dir;  // where a case may write data files, "" for none
};

}  // namespace bedshear::verify
