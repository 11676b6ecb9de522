#include "experiments/report_tables.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "experiments/csv_table.h"
#include "tests/experiments/markdown_table.h"
#include "tests/experiments/report_fixture.h"
#include "tests/support/test_data.h"

namespace sg::experiments::report {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

fs::path TablesSourceDir() {
  const char* env = std::getenv("SG_SOURCE_DIR");
  return env && *env ? fs::path(env) : fs::path(SG_TEST_SOURCE_DIR);
}

class ReportTablesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::WriteExperimentFixture(dir_.path(), "fixture",
                                    testing::StandardFixtureRuns());
    Status s = LoadResults({dir_.path().string()}, &data_);
    ASSERT_TRUE(s.ok()) << s.ToString();
    s = ReadReportedNumbers((TablesSourceDir() / "paper" / "reported").string(),
                            &paper_);
    ASSERT_TRUE(s.ok()) << s.ToString();
  }

  // The expected cell, straight from the run's aggregate.csv on disk:
  // 100 * mean [100 * ci_low, 100 * ci_high] with `decimals` digits.
  std::string FromCsv(const std::string& run, const std::string& metric,
                      const std::string& group, const std::string& over,
                      int decimals) const {
    CsvTable t;
    EXPECT_TRUE(
        CsvTable::Read((dir_.path() / run / "aggregate.csv").string(), &t)
            .ok());
    for (std::size_t r = 0; r < t.rows(); ++r) {
      if (t.Cell(r, "metric") != metric || t.Cell(r, "group") != group ||
          t.Cell(r, "over") != over) {
        continue;
      }
      auto pct = [&](const char* column) {
        char b[64];
        std::snprintf(b, sizeof b, "%.*f", decimals,
                      100.0 * std::stod(t.Cell(r, column)));
        return std::string(b);
      };
      if (t.Cell(r, "ci_low").empty()) return pct("mean");
      return pct("mean") + " [" + pct("ci_low") + ", " + pct("ci_high") + "]";
    }
    return "(absent)";
  }

  testing::ScratchDir dir_;
  ResultsData data_;
  ReportedNumbers paper_;
};

std::vector<std::string> Column(const testing::MarkdownTable& t,
                                const std::string& name) {
  std::vector<std::string> values;
  const int c = t.Column(name);
  EXPECT_GE(c, 0) << name;
  for (const auto& row : t.rows) values.push_back(c >= 0 ? row[c] : "");
  return values;
}

TEST_F(ReportTablesTest, Table2MatchesTheCsvsWithThePaperBeside) {
  ASSERT_TRUE(HasTable2(data_));
  const auto md =
      testing::ParseMarkdownTable(ToMarkdown(BuildTable2(data_, paper_)));
  EXPECT_THAT(Column(md, "Numbers"),
              ElementsAre("paper", "ours", "ours", "paper", "paper", "paper"));
  EXPECT_THAT(Column(md, "Level"), ElementsAre("object", "object", "part",
                                               "object", "object", "object"));
  EXPECT_THAT(Column(md, "Precision (%)")[0], "94.41");
  EXPECT_THAT(Column(md, "Recall (%)")[3], "97.05");
  const std::string run = "surfelgrasp_osd-learn";
  const int p = md.Column("Precision (%)"), r = md.Column("Recall (%)");
  for (int i : {1, 2}) {
    const std::string level = md.rows[i][md.Column("Level")];
    const std::string prefix = "osd_" + level;
    EXPECT_EQ(md.rows[i][p],
              FromCsv(run, prefix + "_precision", "all", "objects", 2));
    EXPECT_EQ(md.rows[i][r],
              FromCsv(run, prefix + "_recall", "all", "objects", 2));
    EXPECT_EQ(md.rows[i][md.Column("Method")], "surfelgrasp");
    EXPECT_EQ(md.rows[i][md.Column("Dataset")], "osd-learn");
    EXPECT_EQ(md.rows[i][md.Column("Frames")], "2 (+1 failed)");
  }
  EXPECT_EQ(md.rows[1][md.Column("Objects")], "5");
  EXPECT_EQ(md.rows[2][md.Column("Objects")], "7");
  EXPECT_EQ(md.rows[2][p], "93.46 [90.12, 96.00]");
}

TEST_F(ReportTablesTest, Table1MarksTheGeneratedFallback) {
  ASSERT_TRUE(HasTable1(data_));
  const ReportTable table = BuildTable1(data_, paper_);
  const auto md = testing::ParseMarkdownTable(ToMarkdown(table));
  ASSERT_EQ(md.rows.size(), 3u);
  EXPECT_THAT(md.header,
              ElementsAre("Method", "Numbers", "Dataset", "Frames", "Objects",
                          "Soda Can", "Coffee Mug", "Cap", "Bowl", "Flashlight",
                          "Cereal Box", "Average"));
  const auto& ours = md.rows[2];
  const std::string run = "surfelgrasp_synthwrgbd-scenes";
  EXPECT_EQ(ours[md.Column("Dataset")],
            "synthwrgbd-scenes [generated fallback]");
  EXPECT_EQ(ours[md.Column("Objects")], "5");
  EXPECT_EQ(ours[md.Column("Soda Can")],
            FromCsv(run, "wrgbd_detected", "category:soda_can", "boxes", 1));
  EXPECT_EQ(ours[md.Column("Bowl")], "50.0 [0.0, 100.0]");
  EXPECT_EQ(ours[md.Column("Cap")], kNoValue);
  EXPECT_EQ(ours[md.Column("Average")],
            FromCsv(run, "wrgbd_category_average", "all", "categories", 1));
  EXPECT_EQ(md.rows[1][md.Column("Average")], "93.3");  // the paper's, beside
  EXPECT_EQ(md.rows[0][md.Column("Soda Can")], "90.3");
  std::string notes;
  for (const std::string& n : table.notes) notes += n + "\n";
  EXPECT_THAT(notes, HasSubstr("GENERATED DATA, not the real dataset"));
  EXPECT_THAT(notes, HasSubstr("root /data/wrgbd not found"));
  EXPECT_THAT(notes, HasSubstr("90% bootstrap CI"));
}

TEST_F(ReportTablesTest, Table3ShowsFoldsLikeThePaper) {
  ASSERT_TRUE(HasTable3(data_));
  const auto md =
      testing::ParseMarkdownTable(ToMarkdown(BuildTable3(data_, paper_)));
  ASSERT_EQ(md.rows.size(), 5u);
  EXPECT_EQ(md.rows[0][md.Column("Distance (%)")], "77.6 ± 2.5");
  EXPECT_EQ(md.rows[0][md.Column("Images")], "1035");
  const auto& ours = md.rows[1];
  EXPECT_EQ(ours[md.Column("Numbers")], "ours");
  EXPECT_EQ(ours[md.Column("Folds")], "image-wise");
  EXPECT_EQ(ours[md.Column("Images")], "4");
  EXPECT_EQ(ours[md.Column("Distance (%)")], "75.0 ± 35.4 [25.0, 100.0]");
  EXPECT_EQ(ours[md.Column("Orientation (%)")], "50.0 ± 0.0 [0.0, 100.0]");
  EXPECT_EQ(ours[md.Column("Rectangle (%)")], kNoValue);
  EXPECT_EQ(md.rows[4][md.Column("Orientation (%)")], "52.9 ± 8.8");
}

TEST_F(ReportTablesTest, OsdCategoryTableMatchesTheCsv) {
  const auto md =
      testing::ParseMarkdownTable(ToMarkdown(BuildOsdCategoryTable(data_)));
  EXPECT_THAT(Column(md, "Category"), ElementsAre("boxes", "stacked boxes"));
  const std::string run = "surfelgrasp_osd-learn";
  for (const auto& row : md.rows) {
    const std::string group = "category:" + row[0];
    EXPECT_EQ(row[md.Column("Precision (%)")],
              FromCsv(run, "osd_part_precision", group, "objects", 2));
    EXPECT_EQ(row[md.Column("Recall (%)")],
              FromCsv(run, "osd_part_recall", group, "objects", 2));
  }
  EXPECT_EQ(md.rows[0][md.Column("Frames")], "1");
  EXPECT_EQ(md.rows[0][md.Column("Objects")], "3");
  EXPECT_EQ(md.rows[1][md.Column("Frames")], kNoValue);
}

}  // namespace
}  // namespace sg::experiments::report
