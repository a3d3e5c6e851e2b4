#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/Commands.hpp"
#include "common/Error.hpp"
#include "common/Suggest.hpp"
#include "verification/Catalogue.hpp"
#include "verification/ReportDocument.hpp"
#include "verification/Timer.hpp"

namespace bedshear::app {

namespace {

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') {
      o += "\\n";
      continue;
    }
    o += c;
  }
  return o + "\"";
}

std::string cell_json(const verify::Cell& c) {
  if (const double* d = std::get_if<double>(&c))
    return std::isfinite(*d) ? fmt::format("{:.17g}", *d) : "null";
  if (const long long* i = std::get_if<long long>(&c)) return std::to_string(*i);
  return quoted(std::get<std::string>(c));
}

// Every table and check, for plots (scripts/plot_report.py) and for comparing runs.
std::string to_json(const std::vector<verify::CaseResult>& results,
                    const std::vector<std::string>& titles) {
  std::string j = "[\n";
  for (std::size_t r = 0; r < results.size(); ++r) {
    const auto& c = results[r];
    j += fmt::format(
        "{{\"name\": {}, \"title\": {}, \"passed\": {}, \"wall_seconds\": {:.6g}, "
        "\"largest_stable_dt\": {}, \"summary\": {}, \"tables\": [",
        quoted(c.name), quoted(titles[r]), c.passed() ? "true" : "false", c.wall_seconds,
        cell_json(c.largest_stable_dt), quoted(c.summary));
    for (std::size_t t = 0; t < c.tables.size(); ++t) {
      const auto& tab = c.tables[t];
      j += fmt::format("{}{{\"title\": {}, \"plot\": {}, \"columns\": [", t ? ", " : "",
                       quoted(tab.title()), quoted(verify::plot_path(c, t)));
      for (std::size_t k = 0; k < tab.columns().size(); ++k)
        j += (k ? ", " : "") + quoted(tab.columns()[k]);
      j += "], \"rows\": [";
      for (std::size_t k = 0; k < tab.rows().size(); ++k) {
        j += k ? ", [" : "[";
        for (std::size_t m = 0; m < tab.rows()[k].size(); ++m)
          j += (m ? ", " : "") + cell_json(tab.rows()[k][m]);
        j += "]";
      }
      j += "]}";
    }
    j += "], \"checks\": [";
    for (std::size_t k = 0; k < c.checks.size(); ++k) {
      const auto& ch = c.checks[k];
      j += fmt::format(
          "{}{{\"what\": {}, \"value\": {}, \"reference\": {}, \"tolerance\": {}, "
          "\"relative\": {}, \"source\": {}, \"passed\": {}}}",
          k ? ", " : "", quoted(ch.what), cell_json(ch.value), cell_json(ch.reference),
          cell_json(ch.tolerance), ch.relative ? "true" : "false", quoted(ch.reference_source),
          ch.passed() ? "true" : "false");
    }
    j += fmt::format("]}}{}\n", r + 1 < results.size() ? "," : "");
  }
  return j + "]\n";
}

}  // namespace

int verify(const VerifyArgs& args) {
  const auto all = verify::catalogue();
  if (args.list) {
    for (const auto& c : all) std::cout << fmt::format("{:<28} {}\n", c.name, c.title);
    return 0;
  }
  std::vector<const verify::CaseEntry*> chosen;
  std::vector<std::string> names;
  for (const auto& c : all) names.push_back(c.name);
  for (const auto& want : args.cases) {
    const verify::CaseEntry* hit = nullptr;
    for (const auto& c : all)
      if (c.name == want) hit = &c;
    if (!hit)
      throw InputError("--case " + want, "no such verification case" + did_you_mean(want, names),
                       "run 'bedshear verify --list' for the names");
    chosen.push_back(hit);
  }
  if (args.cases.empty())
    for (const auto& c : all) chosen.push_back(&c);

  verify::Options opt;
  opt.quick = args.quick;
  opt.output_dir = args.report_dir;
  std::filesystem::create_directories(args.report_dir);

  std::vector<verify::CaseResult> results;
  for (const auto* c : chosen) {
    verify::Timer t;
    verify::CaseResult r;
    try {
      r = c->run(opt);
    } catch (const std::exception& e) {
      // One broken case must not hide the others: it is reported as failed, with the reason.
      r = {};
      r.name = c->name;
      r.summary = std::string("the case stopped with an error: ") + e.what();
    }
    if (r.wall_seconds == 0) r.wall_seconds = t.seconds();
    std::cout << r.text() << std::endl;
    results.push_back(std::move(r));
  }

  std::vector<std::string> titles;
  for (const auto* c : chosen) titles.push_back(c->title);
  int failed = 0;
  for (const auto& r : results) failed += r.passed() ? 0 : 1;
  const std::filesystem::path dir(args.report_dir);
  const auto path = dir / "report.md";
  std::ofstream(path) << verify::report_markdown(results, titles, args.quick,
                                                 std::filesystem::exists(dir / verify::kAtlasPage));
  std::ofstream(dir / "summary.md")
      << fmt::format("{} variant of {} cases: {} passed, {} failed.\n\n",
                     args.quick ? "Quick" : "Full", results.size(), results.size() - failed, failed)
      << verify::summary_table(results, titles);
  std::ofstream(dir / "results.json") << to_json(results, titles);
  std::cout << fmt::format("verification: {} cases, {} passed, {} failed; report: {}\n",
                           results.size(), results.size() - failed, failed, path.string());
  return failed == 0 ? 0 : 1;
}

}  // namespace bedshear::app
