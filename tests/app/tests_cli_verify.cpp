// The verification report as one document: the summary table and the overview plot before any
// case, a plot linked under every table results.json says has one, the stability table with the
// largest step of each hard case as results.json records it; and the rules that decide which
// tables get a plot and what a case's worst error / tolerance is.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "tests/app/Cli.hpp"
#include "verification/ReportDocument.hpp"

using namespace bedshear::test;
using namespace bedshear::verify;
namespace fs = std::filesystem;

TEST(VerifyReport, OpensWithTheSummaryAndTheOverviewAndEmbedsEveryPlot) {
  const fs::path dir = scratch("bedshear_verify_report");
  fs::remove_all(dir);
  const Result r =
      run("verify --quick --case gci_celik --case couette_startup --case hard_lid --report " +
          dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string md = text_of(dir / "report.md");
  const auto first_case = md.find("\n## gci_celik");
  ASSERT_NE(first_case, std::string::npos);
  for (const char* name : {"`gci_celik`", "`couette_startup`", "`hard_lid`", kOverviewPlot})
    EXPECT_LT(md.find(name), first_case) << name;
  // Every plot results.json names is embedded, by its relative path.
  const std::string json = text_of(dir / "results.json");
  const std::regex plot("\"plot\": \"(plots/[^\"]+)\"");
  int plots = 0;
  for (std::sregex_iterator i(json.begin(), json.end(), plot), end; i != end; ++i, ++plots)
    EXPECT_NE(md.find("](" + (*i)[1].str() + ")"), std::string::npos) << (*i)[1].str();
  EXPECT_GE(plots, 1);  // couette_startup's table of error against wall time
  // The stability table gives hard_lid's largest step as results.json holds it.
  const std::smatch m = [&] {
    std::smatch s;
    std::regex_search(json, s,
                      std::regex("\"name\": \"hard_lid\".*?\"largest_stable_dt\": ([^,]+)"));
    return s;
  }();
  ASSERT_EQ(m.size(), 2u);
  const double dt = std::stod(m[1].str());
  EXPECT_GE(dt, 1e-6);  // it holds at the paper's step, or the case would have failed
  const auto stability = md.find("## Stability suite");
  ASSERT_NE(stability, std::string::npos);
  EXPECT_NE(md.find(fmt::format("| `hard_lid` | {} | {:g} |",
                                "Stability: grains pressed against the lid moving at 534 mm/s", dt),
                    stability),
            std::string::npos);
  // summary.md is the table the README shows: one row per case run.
  const std::string summary = text_of(dir / "summary.md");
  EXPECT_NE(summary.find("| `couette_startup` |"), std::string::npos);
  EXPECT_EQ(summary.find("## "), std::string::npos);
}

TEST(VerifyReport, PlotOnlyForErrorAgainstWallTimeWithTwoPoints) {
  CaseResult c;
  c.name = "c";
  Table both("t", {"n", "error [1]", "wall [s]"});
  both.add_row({1LL, 0.1, 0.5});
  both.add_row({2LL, 0.01, 2.0});
  Table one_point("t", {"n", "error [1]", "wall [s]"});
  one_point.add_row({1LL, 0.1, 0.5});
  one_point.add_row({2LL, 0.0, 2.0});  // an exact zero cannot stand on a log axis
  Table no_wall("t", {"n", "error [1]"});
  no_wall.add_row({1LL, 0.1});
  no_wall.add_row({2LL, 0.01});
  c.tables = {both, one_point, no_wall};
  EXPECT_EQ(plot_path(c, 0), "plots/c_0.png");
  EXPECT_EQ(plot_path(c, 1), "");
  EXPECT_EQ(plot_path(c, 2), "");
}

TEST(VerifyReport, WorstErrorRatioIsTheLargestOverTheChecks) {
  CaseResult c;
  c.checks.push_back({"a", 1.01, 1.0, 0.1, true, "x"});      // 0.01 / 0.1 = 0.1
  c.checks.push_back({"b", 3e-13, 0.0, 1e-12, false, "x"});  // 0.3
  EXPECT_NEAR(worst_error_ratio(c), 0.3, 1e-12);
  c.checks.push_back({"exact", 1.0, 1.0, 0.0, false, "x"});  // met: 0
  EXPECT_NEAR(worst_error_ratio(c), 0.3, 1e-12);
  c.checks.push_back({"c", NAN, 0.0, 1.0, false, "x"});  // a run that did not finish
  EXPECT_TRUE(std::isnan(worst_error_ratio(c)));
  EXPECT_TRUE(std::isnan(worst_error_ratio(CaseResult{})));
}

TEST(VerifyReport, LinksTheAtlasPageWhenTheReportFolderHoldsIt) {
  const fs::path dir = scratch("bedshear_verify_report_atlas");
  fs::remove_all(dir);
  const std::string cmd = "verify --quick --case gci_celik --report " + dir.string();
  ASSERT_EQ(run(cmd).status, 0);
  EXPECT_EQ(text_of(dir / "report.md").find(kAtlasPage), std::string::npos);
  fs::create_directories((dir / kAtlasPage).parent_path());
  { std::ofstream(dir / kAtlasPage) << "# atlas\n"; }
  ASSERT_EQ(run(cmd).status, 0);
  const std::string md = text_of(dir / "report.md");
  EXPECT_NE(md.find(fmt::format("]({})", kAtlasPage)), std::string::npos);
  EXPECT_LT(md.find(kAtlasPage), md.find("\n## gci_celik"));  // before the cases
}
