#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/Commands.hpp"
#include "common/Error.hpp"
#include "common/Suggest.hpp"
#include "verification/Catalogue.hpp"
#include "verification/Timer.hpp"

namespace bedshear::app {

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
    verify::CaseResult r = c->run(opt);
    if (r.wall_seconds == 0) r.wall_seconds = t.seconds();
    std::cout << r.text() << std::endl;
    results.push_back(std::move(r));
  }

  int failed = 0;
  std::string md = "# bedshear verification report\n\n| case | result | wall [s] |\n|---|---|---:|\n";
  for (const auto& r : results) {
    failed += r.passed() ? 0 : 1;
    md += fmt::format("| {} | {} | {:.2f} |\n", r.name, r.passed() ? "pass" : "FAIL", r.wall_seconds);
  }
  for (const auto& r : results) {
    md += fmt::format("\n## {}\n\n{}\n\n", r.name, r.summary);
    for (const auto& t : r.tables) md += t.markdown() + "\n";
    md += "| check | value | reference | source | error | tolerance | result |\n"
          "|---|---:|---:|---|---:|---:|---|\n";
    for (const auto& c : r.checks)
      md += fmt::format("| {} | {:.6g} | {:.6g} | {} | {:.3g}{} | {:.3g} | {} |\n", c.what, c.value,
                        c.reference, c.reference_source, c.error(), c.relative ? " (rel)" : "",
                        c.tolerance, c.passed() ? "ok" : "FAIL");
  }
  const auto path = std::filesystem::path(args.report_dir) / "report.md";
  std::ofstream(path) << md;
  std::cout << fmt::format("verification: {} cases, {} passed, {} failed; report: {}\n",
                           results.size(), results.size() - failed, failed, path.string());
  return failed == 0 ? 0 : 1;
}

}  // namespace bedshear::app
