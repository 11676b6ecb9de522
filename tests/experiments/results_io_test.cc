#include "experiments/results_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "datasets/image_io.h"
#include "datasets/synthetic/test_scenes.h"
#include "tests/support/test_data.h"

namespace sg::experiments {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ResultsIoTest, JsonStringsAndNumbers) {
  EXPECT_EQ(JsonString("a\"b\\c\n\t\x01"), "\"a\\\"b\\\\c\\n\\t\\u0001\"");
  EXPECT_EQ(JsonString("caf\xc3\xa9"), "\"caf\xc3\xa9\"");
  EXPECT_EQ(JsonNumber(0.5, 3), "0.500");
  EXPECT_EQ(JsonNumber(-1e-9, 6), "0.000000");
  EXPECT_EQ(JsonNumber(-2.25, 2), "-2.25");
  EXPECT_EQ(JsonNumber(std::nan(""), 3), "null");
  EXPECT_EQ(JsonNumber(INFINITY, 3), "null");
}

Grasp MakeGrasp() {
  Grasp g;
  g.object = 2;
  g.surfel = 5;
  g.score = 0.75f;
  g.p_g = {0.1f, 0.0f, 1.0f};
  g.q_g = {0.15f, 0.0f, 1.0f};
  g.width_m = 0.05f;
  g.approach_point_m = {0.125f, 0.0f, 0.9f};
  g.approach_dir = {0.0f, 0.0f, 1.0f};
  g.T_camera_gripper.translation() = Eigen::Vector3f(0.125f, 0.0f, 1.0f);
  g.pixel_g = {372.0f, 239.5f};
  g.pixel_q = {398.25f, 239.5f};
  g.rect_px = {Eigen::Vector2f(360, 230), Eigen::Vector2f(410, 230),
               Eigen::Vector2f(410, 250), Eigen::Vector2f(360, 250)};
  return g;
}

TEST(ResultsIoTest, GraspsJsonHasTheContractKeys) {
  const std::string json =
      GraspsJson("frame \"1\"", {MakeGrasp(), MakeGrasp()});
  const YAML::Node root = YAML::Load(json);  // JSON is a subset of YAML 1.2
  EXPECT_EQ(root["frame"].as<std::string>(), "frame \"1\"");
  ASSERT_EQ(root["grasps"].size(), 2u);
  const YAML::Node g = root["grasps"][0];
  for (const char* key :
       {"object", "score", "p_g", "q_g", "approach_point", "approach_dir",
        "width_m", "T_camera_gripper", "pixel_g", "pixel_q", "rect_px"}) {
    EXPECT_TRUE(g[key].IsDefined()) << key;
  }
  EXPECT_EQ(g["object"].as<int>(), 2);
  EXPECT_EQ(g["T_camera_gripper"].size(), 16u);
  EXPECT_DOUBLE_EQ(g["T_camera_gripper"][3].as<double>(), 0.125);  // row-major
  EXPECT_DOUBLE_EQ(g["T_camera_gripper"][15].as<double>(), 1.0);
  EXPECT_EQ(g["rect_px"].size(), 4u);
  EXPECT_DOUBLE_EQ(g["rect_px"][1][0].as<double>(), 410.0);
  EXPECT_DOUBLE_EQ(g["pixel_q"][0].as<double>(), 398.25);
  EXPECT_THAT(json, HasSubstr("\"width_m\": 0.050000"));
  EXPECT_EQ(GraspsJson("f", {}),
            "{\n  \"frame\": \"f\",\n  \"grasps\": []\n}\n");
}

TEST(ResultsIoTest, WritesAllFiveFilesAtomically) {
  testing::ScratchDir dir;
  const Frame frame = synth::MakeSmallBoxOnBox();
  RunInfo info{"surfelgrasp", "in.pcd", frame.id, RunOptions{}};
  PipelineResult result;
  ASSERT_TRUE(SurfelGraspPipeline().Run(frame, info.options.method, &result).ok());
  ASSERT_TRUE(
      WriteProcessOutputs(dir.path().string(), frame, info, result).ok());
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());  // no temporary file is left
  EXPECT_THAT(
      names, ::testing::ElementsAre("grasps.json", "objects.png", "overlay.png",
                                    "report.json", "surfels.png"));
  LabelImage objects;
  ASSERT_TRUE(ReadLabelPng(dir.File("objects.png"), &objects).ok());
  EXPECT_EQ(objects.data(), result.segmentation.object_labels.data());
  const YAML::Node report = YAML::Load(ReadAll(dir.File("report.json")));
  EXPECT_EQ(report["objects"].as<int>(), 3);
  EXPECT_EQ(report["grasps"].as<std::size_t>(), result.grasps.size());
  EXPECT_GT(report["total_ms"].as<double>(), 0.0);
  EXPECT_TRUE(report["stages_ms"]["refinement"].IsDefined());
  EXPECT_TRUE(report["stages_cpu_ms"]["grasping"].IsDefined());
  EXPECT_EQ(report["options"]["surfels"]["sigma_px"].as<int>(), 5);
  EXPECT_EQ(report["options"]["refinement"]["method"].as<std::string>(),
            "annealing");
  // grasps.json is byte-identical for the same result.
  const std::string first = ReadAll(dir.File("grasps.json"));
  ASSERT_TRUE(
      WriteProcessOutputs(dir.path().string(), frame, info, result).ok());
  EXPECT_EQ(ReadAll(dir.File("grasps.json")), first);
}

// normals.estimate_axial_noise: report.json records the coefficient the
// noise window used and its source; without the window there is no entry.
TEST(ResultsIoTest, ReportRecordsTheNoiseWindowCoefficient) {
  const RunInfo info{"surfelgrasp", "in.pcd", "f", RunOptions{}};
  PipelineResult result;
  EXPECT_THAT(ReportJson(info, result), ::testing::Not(HasSubstr("normals_noise")));
  result.normals_axial_noise_per_m = 1.425e-3f;
  YAML::Node report = YAML::Load(ReportJson(info, result));
  EXPECT_EQ(report["normals_noise"]["source"].as<std::string>(), "option");
  EXPECT_NEAR(report["normals_noise"]["axial_noise_per_m"].as<double>(), 1.425e-3, 1e-9);
  DepthNoiseEstimate& e = result.depth_noise.emplace();
  e.ok = true, e.axial_noise_per_m = 0.61e-3, e.samples = 250000, e.candidates = 251000;
  e.message = "depth noise: axial noise 6.100e-04 /m";
  result.normals_axial_noise_per_m = 0.61e-3f;
  report = YAML::Load(ReportJson(info, result));
  EXPECT_EQ(report["normals_noise"]["source"].as<std::string>(), "estimate");
  EXPECT_NEAR(report["normals_noise"]["estimate_per_m"].as<double>(), 0.61e-3, 1e-9);
  EXPECT_EQ(report["normals_noise"]["samples"].as<std::size_t>(), 250000u);
  EXPECT_EQ(report["normals_noise"]["message"].as<std::string>(), e.message);
  e.ok = false;
  EXPECT_EQ(YAML::Load(ReportJson(info, result))["normals_noise"]["source"].as<std::string>(),
            "fallback");
}

TEST(ResultsIoTest, UnwritableTargetsFailNamingThePath) {
  testing::ScratchDir dir;
  const std::string missing = dir.File("no/such/dir/grasps.json");
  const Status s = WriteFileAtomic(missing, "{}");
  EXPECT_FALSE(s.ok());
  EXPECT_THAT(s.message(), HasSubstr(missing));
  const Status l = WriteLabelPngAtomic(dir.File("empty.png"), LabelImage());
  EXPECT_FALSE(l.ok());
  EXPECT_FALSE(fs::exists(dir.File("empty.png")));
}

}  // namespace
}  // namespace sg::experiments
