#include "verification/ReportDocument.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bedshear::verify {

namespace {

bool contains(const std::string& s, const char* word) {
  std::string low = s;
  std::transform(low.begin(), low.end(), low.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return low.find(word) != std::string::npos;
}

const double* number(const Cell& c) {
  return std::get_if<double>(&c);
}

std::string ratio_text(double r) {
  return std::isnan(r) ? std::string("-") : fmt::format("{:.3g}", r);
}

}  // namespace

std::string plot_path(const CaseResult& c, std::size_t n) {
  const Table& t = c.tables.at(n);
  const auto& cols = t.columns();
  std::size_t wall = cols.size();
  for (std::size_t k = 0; k < cols.size(); ++k)
    if (contains(cols[k], "wall")) {
      wall = k;
      break;
    }
  if (wall == cols.size()) return "";
  for (std::size_t e = 0; e < cols.size(); ++e) {
    if (e == wall || !contains(cols[e], "error")) continue;
    int points = 0;
    for (const auto& row : t.rows()) {
      if (row.size() <= std::max(e, wall)) continue;
      const double* w = number(row[wall]);
      const double* v = number(row[e]);
      if (w && v && *w > 0 && std::isfinite(*v) && *v != 0) ++points;
    }
    if (points >= 2) return fmt::format("plots/{}_{}.png", c.name, n);
  }
  return "";
}

double worst_error_ratio(const CaseResult& c) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (c.checks.empty()) return nan;
  double worst = 0;
  for (const auto& ch : c.checks) {
    const double e = ch.error();
    if (!std::isfinite(e)) return nan;
    // An exact check (tolerance 0) counts 0 when met and without bound when not.
    worst =
        std::max(worst, ch.tolerance > 0 ? e / ch.tolerance
                                         : (e == 0 ? 0 : std::numeric_limits<double>::infinity()));
  }
  return worst;
}

std::string summary_table(const std::vector<CaseResult>& results,
                          const std::vector<std::string>& titles) {
  std::string md =
      "| case | what it checks | result | worst error / tolerance | wall [s] |\n"
      "|---|---|---|---:|---:|\n";
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& r = results[k];
    md +=
        fmt::format("| `{}` | {} | {} | {} | {:.2f} |\n", r.name, titles.at(k),
                    r.passed() ? "pass" : "FAIL", ratio_text(worst_error_ratio(r)), r.wall_seconds);
  }
  return md;
}

std::string report_markdown(const std::vector<CaseResult>& results,
                            const std::vector<std::string>& titles, bool quick, bool with_atlas) {
  int failed = 0;
  double wall = 0;
  for (const auto& r : results) {
    failed += r.passed() ? 0 : 1;
    wall += r.wall_seconds;
  }
  std::string md = fmt::format(
      "# bedshear verification report\n\n{} variant: {} cases, {} passed, {} failed, {:.0f} s of "
      "wall time. Each case compares the code with an independent reference through checks, a "
      "value against its reference with a stated tolerance; *worst error / tolerance* is the "
      "largest of its checks' ratios (a case passes when every ratio is at most 1).\n\n",
      quick ? "Quick" : "Full", results.size(), results.size() - failed, failed, wall);
  md += summary_table(results, titles);
  md += fmt::format(
      "\n![Worst error / tolerance of every case against its wall time]({})\n\n"
      "*Accuracy and cost of every case: worst error / tolerance against wall time; the "
      "stability cases are marked apart.*\n",
      kOverviewPlot);
  if (with_atlas)
    md += fmt::format(
        "\nWhat the numerical settings and the coupling effects cost and change in a sheared bed: "
        "[the accuracy-cost atlas of the bed]({}) (`scripts/atlas.sh`).\n",
        kAtlasPage);

  std::string hard;
  for (std::size_t k = 0; k < results.size(); ++k)
    if (results[k].name.rfind("hard_", 0) == 0)
      hard += fmt::format("| `{}` | {} | {} | {} |\n", results[k].name, titles.at(k),
                          results[k].largest_stable_dt > 0
                              ? fmt::format("{:g}", results[k].largest_stable_dt)
                              : std::string("none tried"),
                          results[k].passed() ? "pass" : "FAIL");
  if (!hard.empty())
    md += fmt::format(
        "\n## Stability suite\n\nEach hard case runs at a scan of DEM steps (each variant at its "
        "fluid step, the paper's 1e-4 s unless said) and asserts at the paper's DEM step that the "
        "run stays finite, bounded and conserving: "
        "grain speeds below what the box can give, alpha at or above its floor, the solid volume "
        "on the grid, the momentum budget and no energy created (the energy probe's balance). "
        "The largest step is the largest of the scan ({}) up to which every step of every "
        "asserted variant held.\n\n"
        "| case | what it exercises | largest DEM step that holds [s] | result |\n"
        "|---|---|---:|---|\n{}",
        quick ? "quick: 1e-6 and 2e-6 s" : "0.5 to 20 us, stopped at the first failure", hard);

  for (const auto& r : results) {
    md += fmt::format("\n## {}\n\n{}\n\n", r.name, r.summary);
    for (std::size_t n = 0; n < r.tables.size(); ++n) {
      md += r.tables[n].markdown() + "\n";
      const std::string plot = plot_path(r, n);
      if (!plot.empty()) md += fmt::format("![{}: {}]({})\n\n", r.name, r.tables[n].title(), plot);
    }
    md +=
        "| check | value | reference | source | error | tolerance | result |\n"
        "|---|---:|---:|---|---:|---:|---|\n";
    for (const auto& c : r.checks)
      md += fmt::format("| {} | {:.6g} | {:.6g} | {} | {:.3g}{} | {:.3g} | {} |\n", c.what, c.value,
                        c.reference, c.reference_source, c.error(), c.relative ? " (rel)" : "",
                        c.tolerance, c.passed() ? "ok" : "FAIL");
  }
  return md;
}

}  // namespace bedshear::verify
