#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "datasets/image_io.h"
#include "datasets/pcd_io.h"
#include "datasets/synthetic/test_scenes.h"
#include "tests/experiments/cli/cli_runner.h"

namespace sg {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr const char* kOutputs[] = {"surfels.png", "objects.png", "grasps.json",
                                    "overlay.png", "report.json"};

std::string WriteSceneAsPcd(const testing::ScratchDir& dir) {
  const Frame frame = synth::MakeSmallBoxOnBox();
  const std::string path = dir.File("stacked.pcd");
  EXPECT_TRUE(WritePcd(path, frame, PcdEncoding::kBinaryCompressed,
                       &*frame.ground_truth.part_labels)
                  .ok());
  return path;
}

void ExpectOutputs(const std::string& out, int width, int height) {
  for (const char* name : kOutputs) {
    EXPECT_TRUE(fs::exists(fs::path(out) / name)) << name;
  }
  for (const char* name : {"surfels.png", "objects.png"}) {
    LabelImage labels;
    ASSERT_TRUE(ReadLabelPng((fs::path(out) / name).string(), &labels).ok())
        << name;
    EXPECT_EQ(labels.width(), width) << name;
    EXPECT_EQ(labels.height(), height) << name;
  }
}

TEST(ProcessCommandTest, WritesAllFiveOutputsForAPcd) {
  testing::ScratchDir dir;
  const std::string input = WriteSceneAsPcd(dir);
  const std::string out = dir.File("out");
  const testing::CliResult r = testing::RunCli(
      {"process", input, "--out", out, "--set", "refinement.max_iterations=3"},
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_THAT(r.out, HasSubstr("3 objects"));
  ExpectOutputs(out, 640, 480);
  const YAML::Node grasps = YAML::LoadFile(out + "/grasps.json");
  ASSERT_TRUE(grasps["grasps"].IsSequence());
  EXPECT_TRUE(grasps["frame"].IsScalar());
  const YAML::Node report = YAML::LoadFile(out + "/report.json");
  EXPECT_EQ(grasps["grasps"].size(), report["grasps"].as<std::size_t>());
  EXPECT_EQ(report["method"].as<std::string>(), "surfelgrasp");
  EXPECT_EQ(report["objects"].as<int>(), 3);
  EXPECT_EQ(report["options"]["refinement"]["max_iterations"].as<int>(), 3);
  for (const char* stage : {"normals", "features", "two_pass", "refinement",
                            "grouping", "grasping"}) {
    EXPECT_TRUE(report["stages_ms"][stage].IsDefined()) << stage;
  }
}

TEST(ProcessCommandTest, CeresRefinerWritesItsCostPerRound) {
  testing::ScratchDir dir;
  const std::string input = WriteSceneAsPcd(dir);
  const std::string out = dir.File("out");
  const testing::CliResult r = testing::RunCli(
      {"process", input, "--out", out, "--set", "refinement=ceres", "--set",
       "refinement.ceres.max_rounds=4"},
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectOutputs(out, 640, 480);
  const YAML::Node report = YAML::LoadFile(out + "/report.json");
  EXPECT_EQ(report["options"]["refinement"]["method"].as<std::string>(), "ceres");
  EXPECT_EQ(report["options"]["refinement"]["ceres"]["max_rounds"].as<int>(), 4);
  const YAML::Node refinement = report["refinement"];
  EXPECT_EQ(refinement["refiner"].as<std::string>(), "ceres");
  ASSERT_TRUE(refinement["cost_history"].IsSequence());
  EXPECT_EQ(refinement["cost_history"].size(), refinement["iterations"].as<std::size_t>());
  EXPECT_LE(refinement["iterations"].as<int>(), 4);
  EXPECT_GT(refinement["initial_cost"].as<double>(), 0.0);
  EXPECT_TRUE(refinement["diagnostics"].IsSequence());
  EXPECT_EQ(report["objects"].as<int>(), 3);
}

TEST(ProcessCommandTest, ConfigThenSetInOrder) {
  testing::ScratchDir dir;
  const std::string input = WriteSceneAsPcd(dir);
  const std::string config = dir.File("c.yaml");
  std::ofstream(config) << "refinement: none\nsurfels:\n  sigma_px: 7\n";
  // A --set before INPUT takes one value only.
  const testing::CliResult r = testing::RunCli(
      {"process", "--set", "surfels.sigma_px=5", input, "--out", dir.File("o"),
       "--config", config, "--set", "run_grasping=false"},
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node report = YAML::LoadFile(dir.File("o/report.json"));
  EXPECT_EQ(report["options"]["refinement"]["method"].as<std::string>(),
            "none");
  EXPECT_EQ(report["options"]["surfels"]["sigma_px"].as<int>(), 5);
  EXPECT_EQ(report["grasps"].as<int>(), 0);
}

TEST(ProcessCommandTest, CornellSampleEndToEnd) {
  SG_REQUIRE_SHARED_DATA(data);
  const fs::path input = data / "cornell-sample" / "pcd0100d.tiff";
  if (!fs::exists(input)) GTEST_SKIP() << input << " not found";
  testing::ScratchDir dir;
  const std::string out = dir.File("cornell");
  const testing::CliResult r =
      testing::RunCli({"process", input.string(), "--out", out}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectOutputs(out, 640, 480);
  const YAML::Node grasps = YAML::LoadFile(out + "/grasps.json");
  EXPECT_EQ(grasps["frame"].as<std::string>(), "pcd0100");
}

void ExpectFailure(const std::vector<std::string>& args, int code,
                   const std::string& problem, const testing::ScratchDir& dir) {
  const testing::CliResult r = testing::RunCli(args, dir);
  EXPECT_EQ(r.exit_code, code) << args.back() << ": " << r.err;
  EXPECT_EQ(r.ErrLines(), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("error: ")) << r.err;
  EXPECT_THAT(r.err, HasSubstr(problem)) << r.err;
}

TEST(ProcessCommandTest, BadInputsAreOneLineErrors) {
  testing::ScratchDir dir;
  const std::string out = dir.File("out");
  ExpectFailure({"process", dir.File("missing.pcd"), "--out", out}, 1,
                "no such file", dir);
  ExpectFailure({"process", dir.File("scene.obj"), "--out", out}, 1,
                "unsupported input", dir);
  std::ofstream(dir.File("junk.pcd")) << "not a point cloud at all\n";
  ExpectFailure({"process", dir.File("junk.pcd"), "--out", out}, 1, "junk.pcd",
                dir);
  ASSERT_TRUE(WritePcd(dir.File("nan.pcd"), Frame::Allocate("n", 64, 48),
                       PcdEncoding::kBinary)
                  .ok());
  ExpectFailure({"process", dir.File("nan.pcd"), "--out", out}, 1, "nan.pcd",
                dir);
  const std::string file = dir.File("a_file");
  std::ofstream(file) << "x";
  const std::string input = WriteSceneAsPcd(dir);
  ExpectFailure({"process", input, "--out", file + "/sub"}, 1,
                "cannot create the output directory", dir);
  ExpectFailure({"process", input, "--out", out, "--method", "deeplab"}, 1,
                "known methods: surfelgrasp", dir);
  ExpectFailure(
      {"process", input, "--out", out, "--config", dir.File("none.yaml")}, 1,
      "none.yaml", dir);
  EXPECT_FALSE(fs::exists(fs::path(out) / "report.json"));
}

TEST(ProcessCommandTest, SetErrors) {
  testing::ScratchDir dir;
  const std::string input = WriteSceneAsPcd(dir);
  const std::string out = dir.File("out");
  // Malformed: a usage error.
  ExpectFailure({"process", input, "--out", out, "--set", "surfels.sigma_px"},
                2, "expected key=value", dir);
  ExpectFailure({"process", input, "--out", out, "--set", "=3"}, 2,
                "expected key=value", dir);
  // Well-formed but wrong: a failure.
  ExpectFailure({"process", input, "--out", out, "--set", "surfels.bogus=1"}, 1,
                "unknown option key 'surfels.bogus'", dir);
  ExpectFailure(
      {"process", input, "--out", out, "--set", "surfels.sigma_px=abc"}, 1,
      "option surfels.sigma_px: value 'abc'", dir);
  ExpectFailure(
      {"process", input, "--out", out, "--set", "grasping.max_opening_m=9"}, 1,
      "out of range", dir);
  ExpectFailure({"process", input, "--out", out, "--set", "surfels.sigma_px=4"},
                1, "invalid options: surfels", dir);
  ExpectFailure({"process", input, "--out", out, "--set", "refinement.ceres.loss=l1"},
                1, "is not one of cauchy|huber", dir);
  EXPECT_EQ(testing::RunCli({"process", input}, dir).exit_code,
            2);  // --out required
  EXPECT_EQ(testing::RunCli({"process", "--out", out}, dir).exit_code, 2);
  const testing::CliResult help = testing::RunCli({"process", "--help"}, dir);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.out, HasSubstr("2 usage error"));
  EXPECT_THAT(help.out, HasSubstr("--set"));
}

}  // namespace
}  // namespace sg
