#include "experiments/report_paper.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "tests/experiments/report_fixture.h"
#include "tests/support/test_data.h"

namespace sg::experiments::report {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

fs::path PaperSourceDir() {
  const char* env = std::getenv("SG_SOURCE_DIR");
  return env && *env ? fs::path(env) : fs::path(SG_TEST_SOURCE_DIR);
}

ReportedNumbers Repo() {
  ReportedNumbers n;
  const Status s = ReadReportedNumbers(
      (PaperSourceDir() / "paper" / "reported").string(), &n);
  EXPECT_TRUE(s.ok()) << s.ToString();
  return n;
}

TEST(ReportPaperTest, ReadsTheRepositoryCsvs) {
  const ReportedNumbers n = Repo();
  ASSERT_NE(n.table2.Value(kPaperMethod, "precision"), nullptr);
  EXPECT_DOUBLE_EQ(*n.table2.Value(kPaperMethod, "precision"), 94.41);
  EXPECT_DOUBLE_EQ(*n.table1.Value("mishra2012", "average"), 90.3);
  EXPECT_DOUBLE_EQ(*n.table3.Value("richtsfeld2008", "distance_std"), 10.5);
  EXPECT_EQ(n.table1.columns.size(), 7u);
  EXPECT_EQ(n.table1.Value(kPaperMethod, "no_such_column"), nullptr);
  EXPECT_EQ(n.table2.rows.front().method, kPaperMethod);
  EXPECT_EQ(PaperCounterpart("surfelgrasp"), kPaperMethod);
  EXPECT_EQ(PaperCounterpart("slic"), "");
  EXPECT_EQ(ReportedMethodName("jiang2011"), "Jiang et al. 2011 [13]");
  EXPECT_EQ(ReportedMethodName("unknown"), "unknown");
}

// The numbers of the paper text's row starting with `label` after the line
// starting with `table` ("Table 2.").
std::vector<double> PaperRow(const std::string& text, const std::string& table,
                             const std::string& label) {
  std::istringstream in(text);
  std::string line;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind(table, 0) == 0) in_table = true;
    if (!in_table || line.rfind(label + "\t", 0) != 0) continue;
    std::vector<double> values;
    const std::string rest = line.substr(label.size());
    const std::regex number("[0-9]+(\\.[0-9]+)?");
    for (auto it = std::sregex_iterator(rest.begin(), rest.end(), number);
         it != std::sregex_iterator(); ++it) {
      values.push_back(std::stod(it->str()));
    }
    return values;
  }
  return {};
}

void ExpectTranscribed(const std::string& text, const std::string& table,
                       const ReportedTable& csv,
                       const std::map<std::string, std::string>& labels) {
  for (const auto& [label, method] : labels) {
    const std::vector<double> paper = PaperRow(text, table, label);
    ASSERT_EQ(paper.size(), csv.columns.size()) << table << " " << label;
    for (std::size_t i = 0; i < paper.size(); ++i) {
      const double* v = csv.Value(method, csv.columns[i]);
      ASSERT_NE(v, nullptr) << method << " " << csv.columns[i];
      EXPECT_DOUBLE_EQ(*v, paper[i])
          << table << " " << label << " " << csv.columns[i];
    }
  }
  EXPECT_EQ(csv.rows.size(), labels.size()) << table;
}

// paper/reported/*.csv against the paper's own text (../shared/paper).
TEST(ReportPaperTest, CsvsMatchThePaperText) {
  const fs::path paper_dir = PaperSourceDir() / ".." / "shared" / "paper";
  if (!fs::is_directory(paper_dir)) {
    GTEST_SKIP() << "../shared/paper not found: cannot check the "
                    "transcription against the paper text";
  }
  std::string text;
  for (const auto& e : fs::directory_iterator(paper_dir)) {
    if (e.path().extension() == ".txt") {
      text += testing::ReadText(e.path());
    }
  }
  ASSERT_FALSE(text.empty());
  const ReportedNumbers n = Repo();
  ExpectTranscribed(text, "Table 1.", n.table1,
                    {{"Method in [20]", "mishra2012"}, {"Ours", "asif2014"}});
  ExpectTranscribed(text, "Table 2.", n.table2,
                    {{"Ours", "asif2014"},
                     {"[27] two SVMs", "richtsfeld2014_two_svms"},
                     {"[27] one SVM", "richtsfeld2014_one_svm"},
                     {"[20]", "mishra2012"}});
  ExpectTranscribed(text, "Table 3.", n.table3,
                    {{"Ours", "asif2014"},
                     {"[13]", "jiang2011"},
                     {"[24]", "rao2010"},
                     {"[28]", "richtsfeld2008"}});
  // Table 1's columns in the paper's order.
  EXPECT_THAT(text, HasSubstr("Soda Can\tCoffee Mug\tCap\tBowl\tFlashlight\t"
                              "Cereal Box\tAverage"));
  EXPECT_EQ(n.table1.columns,
            (std::vector<std::string>{"soda_can", "coffee_mug", "cap", "bowl",
                                      "flashlight", "cereal_box", "average"}));
}

TEST(ReportPaperTest, BadReportedFilesAreNamed) {
  testing::ScratchDir dir;
  ReportedNumbers n;
  Status s = ReadReportedNumbers(dir.path().string(), &n);
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_THAT(s.message(), HasSubstr("table1_wrgbd.csv"));
  for (const char* f :
       {"table1_wrgbd.csv", "table2_osd.csv", "table3_cornell.csv"}) {
    fs::copy_file(PaperSourceDir() / "paper" / "reported" / f, dir.path() / f);
  }
  ASSERT_TRUE(ReadReportedNumbers(dir.path().string(), &n).ok());
  testing::WriteText(dir.path() / "table2_osd.csv",
                     "method,precision,recall\nasif2014,194.41,96.2\n");
  s = ReadReportedNumbers(dir.path().string(), &n);
  EXPECT_THAT(s.message(), HasSubstr("table2_osd.csv:2: precision = 194.41"));
  testing::WriteText(dir.path() / "table2_osd.csv", "method,precision\nx,1\n");
  s = ReadReportedNumbers(dir.path().string(), &n);
  EXPECT_THAT(s.message(), HasSubstr("missing column(s) recall"));
}

}  // namespace
}  // namespace sg::experiments::report
