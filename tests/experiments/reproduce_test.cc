#include "experiments/reproduce.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/test_data.h"

namespace sg::experiments::report {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::vector<std::string> Values(const YAML::Node& list) {
  std::vector<std::string> v;
  for (const YAML::Node& n : list) v.push_back(n.Scalar());
  return v;
}

TEST(ReproduceTest, ThinSweepsKeepsEndsAndEvenSpacing) {
  const std::string config =
      "name: fig6\n"
      "methods:\n"
      "  - name: slic\n"
      "    sweep:\n"
      "      slic.region_size_px: [40, 28, 20, 14, 10]\n"
      "  - name: surfelgrasp\n"
      "    set: {refinement: none}\n"
      "    sweep: {surfels.comparator.threshold: [1.0, 2.5]}\n"
      "  - name: lccp\n";
  std::string thinned;
  ASSERT_TRUE(ThinSweeps(config, "fig6.yaml", 3, &thinned).ok());
  const YAML::Node root = YAML::Load(thinned);
  EXPECT_EQ(root["name"].Scalar(), "fig6");
  EXPECT_THAT(Values(root["methods"][0]["sweep"]["slic.region_size_px"]),
              ElementsAre("40", "20", "10"));
  EXPECT_THAT(
      Values(root["methods"][1]["sweep"]["surfels.comparator.threshold"]),
      ElementsAre("1.0", "2.5"));
  EXPECT_EQ(root["methods"][1]["set"]["refinement"].Scalar(), "none");
  EXPECT_EQ(root["methods"][2]["name"].Scalar(), "lccp");
  ASSERT_TRUE(ThinSweeps(config, "fig6.yaml", 2, &thinned).ok());
  EXPECT_THAT(
      Values(YAML::Load(thinned)["methods"][0]["sweep"]["slic.region_size_px"]),
      ElementsAre("40", "10"));
}

TEST(ReproduceTest, BadInputsAreNamed) {
  std::string thinned;
  EXPECT_THAT(ThinSweeps("a: [1, 2", "x.yaml", 3, &thinned).message(),
              HasSubstr("x.yaml"));
  EXPECT_FALSE(ThinSweeps("a: 1", "x.yaml", 1, &thinned).ok());
  testing::ScratchDir dir;
  ReproduceOptions o;
  o.binary = "/bin/false";
  o.configs_dir = dir.File("no-configs");
  o.out_dir = dir.File("out");
  std::ostringstream log;
  ReportSummary summary;
  Status s = Reproduce(o, log, &summary);
  EXPECT_THAT(s.message(), HasSubstr("no-configs/fig6.yaml: config not found"));
  o.jobs = 0;
  s = Reproduce(o, log, &summary);
  EXPECT_THAT(s.message(), HasSubstr("--jobs must be at least 1"));
}

TEST(ReproduceTest, AFailingExperimentStopsWithItsName) {
  testing::ScratchDir dir;
  for (const std::string& name : ReproduceConfigs()) {
    std::ofstream(dir.File(name + ".yaml")) << "name: " << name << "\n";
  }
  ReproduceOptions o;
  o.binary = "/bin/false";  // exits 1 like a failing `experiment`
  o.configs_dir = dir.path().string();
  o.out_dir = dir.File("out");
  o.quick = true;
  std::ostringstream log;
  ReportSummary summary;
  const Status s = Reproduce(o, log, &summary);
  EXPECT_THAT(s.message(), HasSubstr("experiment fig6"));
  EXPECT_THAT(s.message(), HasSubstr("exit code 1"));
  EXPECT_THAT(log.str(), HasSubstr("/bin/false experiment"));
  EXPECT_THAT(log.str(), HasSubstr("--max-frames 9"));
  EXPECT_TRUE(std::filesystem::exists(dir.File("out/quick-configs/fig6.yaml")));
  EXPECT_EQ(QuickMaxFrames("table3_cornell"), 15);
  EXPECT_EQ(QuickMaxFrames("table2_osd"), 15);
}

}  // namespace
}  // namespace sg::experiments::report
