#include "verification/Report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace bedshear::verify {

namespace {
std::string cell_text(const Cell& c) {
  if (const double* d = std::get_if<double>(&c)) return fmt::format("{:.6g}", *d);
  if (const long long* i = std::get_if<long long>(&c)) return std::to_string(*i);
  return std::get<std::string>(c);
}
}  // namespace

std::string Table::text() const {
  std::vector<std::size_t> w(columns_.size());
  for (std::size_t c = 0; c < columns_.size(); ++c) w[c] = columns_[c].size();
  for (const auto& r : rows_)
    for (std::size_t c = 0; c < r.size() && c < w.size(); ++c)
      w[c] = std::max(w[c], cell_text(r[c]).size());
  std::string s = title_ + "\n";
  auto line = [&](auto get) {
    for (std::size_t c = 0; c < w.size(); ++c) s += fmt::format("  {:>{}}", get(c), w[c]);
    s += "\n";
  };
  line([&](std::size_t c) { return columns_[c]; });
  for (const auto& r : rows_)
    line([&](std::size_t c) { return c < r.size() ? cell_text(r[c]) : ""; });
  return s;
}

std::string Table::markdown() const {
  std::string s = "**" + title_ + "**\n\n|";
  for (const auto& c : columns_) s += " " + c + " |";
  s += "\n|";
  for (std::size_t c = 0; c < columns_.size(); ++c) s += " ---: |";
  s += "\n";
  for (const auto& r : rows_) {
    s += "|";
    for (const auto& c : r) s += " " + cell_text(c) + " |";
    s += "\n";
  }
  return s;
}

double Check::error() const {
  const double d = std::abs(value - reference);
  return relative ? d / std::abs(reference) : d;
}

bool Check::passed() const {
  return std::isfinite(value) && error() <= tolerance;
}

bool CaseResult::passed() const {
  return !checks.empty() &&
         std::all_of(checks.begin(), checks.end(), [](const Check& c) { return c.passed(); });
}

std::string CaseResult::text() const {
  std::string s = fmt::format("== {} ({:.2f} s) {}\n{}\n", name, wall_seconds,
                              passed() ? "PASS" : "FAIL", summary);
  for (const auto& t : tables) s += "\n" + t.text();
  s += "\nchecks:\n";
  for (const auto& c : checks)
    s += fmt::format("  [{}] {}: {:.6g} vs {:.6g} ({}), error {:.3g} {} tolerance {:.3g}\n",
                     c.passed() ? "ok" : "FAIL", c.what, c.value, c.reference, c.reference_source,
                     c.error(), c.relative ? "relative," : "absolute,", c.tolerance);
  return s;
}

}  // namespace bedshear::verify
