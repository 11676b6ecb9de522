#include "experiments/report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "experiments/report_fig6.h"
#include "tests/experiments/markdown_table.h"
#include "tests/experiments/report_fixture.h"
#include "tests/support/test_data.h"

namespace sg::experiments::report {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

fs::path SourceDir() {
  const char* env = std::getenv("SG_SOURCE_DIR");
  return env && *env ? fs::path(env) : fs::path(SG_TEST_SOURCE_DIR);
}

ReportOptions Options(const testing::ScratchDir& dir, bool plots) {
  ReportOptions o;
  o.results_dirs = {dir.File("exp")};
  o.out_dir = dir.File("report");
  o.reported_dir = (SourceDir() / "paper" / "reported").string();
  o.plot_script = (SourceDir() / "experiments" / "plots" / "fig6.py").string();
  o.plots = plots;
  return o;
}

TEST(ReportTest, WritesEveryTableAndThePlotData) {
  testing::ScratchDir dir;
  testing::WriteExperimentFixture(dir.path() / "exp", "fixture",
                                  testing::StandardFixtureRuns());
  ReportSummary summary;
  const Status s = WriteReport(Options(dir, false), &summary);
  ASSERT_TRUE(s.ok()) << s.ToString();
  EXPECT_EQ(summary.runs, 5);
  const fs::path out = dir.path() / "report";
  for (const char* f :
       {"report.md", "report.tex", "tables/table1_wrgbd.md",
        "tables/table1_wrgbd.tex", "tables/table2_osd.md",
        "tables/table2_osd_categories.tex", "tables/table3_cornell.md",
        "tables/fig6_osd-learn.md", "figures/fig6_osd-learn.csv"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
    EXPECT_THAT(summary.written, Contains(f));
  }
  EXPECT_FALSE(fs::exists(out / "figures/fig6_osd-learn.png"));
  const std::string md = testing::ReadText(out / "report.md");
  EXPECT_THAT(md, HasSubstr("> **Warning.** GENERATED FALLBACK DATA: "
                            "synthwrgbd-scenes"));
  EXPECT_THAT(md,
              HasSubstr("![Fig. 6 on osd-learn](figures/fig6_osd-learn.png)"));
  EXPECT_THAT(md, HasSubstr(testing::ReadText(out / "tables/table2_osd.md")));
  EXPECT_THAT(md, HasSubstr("code revision(s) abc123"));
  const std::string tex = testing::ReadText(out / "report.tex");
  EXPECT_THAT(tex, HasSubstr("\\input{tables/table3_cornell}"));
  EXPECT_THAT(tex, HasSubstr("\\end{document}"));
  EXPECT_THAT(summary.warnings, Contains(HasSubstr("GENERATED FALLBACK")));
}

TEST(ReportTest, ListsSkippedMethodsAndReplacedDatasets) {
  testing::ScratchDir dir;
  testing::WriteExperimentFixture(
      dir.path() / "exp", "fixture", testing::StandardFixtureRuns(),
      {"vccs (vccs): no method 'vccs' is registered"});
  ReportSummary summary;
  Status s = WriteReport(Options(dir, false), &summary);
  ASSERT_TRUE(s.ok()) << s.ToString();
  const std::string md =
      testing::ReadText(dir.path() / "report" / "report.md");
  EXPECT_THAT(md, HasSubstr("### Skipped"));
  EXPECT_THAT(md, HasSubstr("- Method skipped: fixture: vccs (vccs): no "
                            "method 'vccs' is registered"));
  EXPECT_THAT(md, HasSubstr("- Dataset replaced by generated data: "
                            "synthwrgbd-scenes"));
  EXPECT_THAT(summary.warnings, Contains(HasSubstr("method skipped: fixture")));
  EXPECT_THAT(testing::ReadText(dir.path() / "report" / "report.tex"),
              HasSubstr("\\item Method skipped: fixture: vccs"));

  // Nothing skipped and nothing generated: the report says so.
  testing::ScratchDir real;
  auto runs = testing::StandardFixtureRuns();
  for (auto& r : runs) r.fallback = false;
  testing::WriteExperimentFixture(real.path() / "exp", "fixture", runs);
  s = WriteReport(Options(real, false), &summary);
  ASSERT_TRUE(s.ok()) << s.ToString();
  EXPECT_THAT(testing::ReadText(real.path() / "report" / "report.md"),
              HasSubstr("Nothing: every configured method ran on its real "
                        "dataset."));
}

TEST(ReportTest, SaysWhichTablesAreMissing) {
  testing::ScratchDir dir;
  auto runs = testing::StandardFixtureRuns();
  runs.resize(3);  // OSD only
  testing::WriteExperimentFixture(dir.path() / "exp", "osd_only", runs);
  ReportSummary summary;
  ASSERT_TRUE(WriteReport(Options(dir, false), &summary).ok());
  const std::string md = testing::ReadText(dir.path() / "report/report.md");
  EXPECT_THAT(md, HasSubstr("### Table 1 (WRGBD)\n\n_Not in these results"));
  EXPECT_THAT(md, HasSubstr("### Table 3 (Cornell)"));
  EXPECT_FALSE(fs::exists(dir.path() / "report/tables/table1_wrgbd.md"));
  EXPECT_THAT(md, Not(HasSubstr("Warning.")));
}

TEST(ReportTest, ResultsWithoutReportMetricsFail) {
  testing::ScratchDir dir;
  testing::FixtureRun run =
      testing::MakeRun("slic_osd-learn", "slic", "osd", "osd", "learn");
  run.aggregate = {"segments,all,frames,1,0,5,0,5,5,5,5"};
  testing::WriteExperimentFixture(dir.path() / "exp", "e", {run});
  ReportSummary summary;
  const Status s = WriteReport(Options(dir, false), &summary);
  EXPECT_EQ(s.code(), StatusCode::kFailedPrecondition);
  EXPECT_THAT(s.message(), HasSubstr("no run has the metrics"));
  ReportOptions bad = Options(dir, false);
  bad.out_dir.clear();
  EXPECT_THAT(WriteReport(bad, &summary).message(),
              HasSubstr("no output directory"));
}

TEST(ReportTest, PlotsWhenMatplotlibIsThere) {
  testing::ScratchDir dir;
  testing::WriteExperimentFixture(dir.path() / "exp", "fixture",
                                  testing::StandardFixtureRuns());
  const ReportOptions o = Options(dir, true);
  PlotTool tool;
  const Status found = FindPlotTool("", o.plot_script, &tool);
  ReportSummary summary;
  const Status s = WriteReport(o, &summary);
  // Tables are written either way.
  EXPECT_TRUE(fs::exists(dir.path() / "report/tables/table2_osd.md"));
  if (!found.ok()) {
    EXPECT_THAT(s.message(), HasSubstr("but no plots"));
    GTEST_SKIP() << "no plots: " << found.ToString();
  }
  ASSERT_TRUE(s.ok()) << s.ToString();
  for (const char* ext : {".png", ".pdf"}) {
    const fs::path f =
        dir.path() / "report/figures" / ("fig6_osd-learn" + std::string(ext));
    ASSERT_TRUE(fs::exists(f)) << f;
    EXPECT_GT(fs::file_size(f), 1000u);
  }
}

TEST(ReportTest, AMissingPlotInterpreterIsNamed) {
  testing::ScratchDir dir;
  testing::WriteExperimentFixture(dir.path() / "exp", "fixture",
                                  testing::StandardFixtureRuns());
  ReportOptions o = Options(dir, true);
  o.python = dir.File("no-such-python");
  ReportSummary summary;
  const Status s = WriteReport(o, &summary);
  EXPECT_THAT(s.message(), HasSubstr("no-such-python"));
  EXPECT_THAT(s.message(), HasSubstr("tables written to"));
  EXPECT_TRUE(fs::exists(dir.path() / "report/report.md"));
}

}  // namespace
}  // namespace sg::experiments::report
