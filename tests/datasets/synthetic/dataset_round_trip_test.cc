// Round trips of the synthetic writers through the real-format loaders:
// generate -> WriteSynthDataset -> OpenOsdDataset / OpenCornellDataset /
// OpenWrgbdDataset -> compare with the in-memory frame, within the
// quantisation each format implies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "datasets/cornell.h"
#include "datasets/osd.h"
#include "datasets/synthetic/dataset_writer.h"
#include "datasets/synthetic/generators.h"
#include "datasets/synthetic/random.h"
#include "datasets/wrgbd.h"
#include "tests/support/test_data.h"

namespace sg::synth {
namespace {

constexpr std::uint64_t kSeed = 2014;
const char* const kPresets[] = {"boxes",     "stacked", "occluded",
                                "cylindric", "mixed",   "complex"};

SynthDatasetOptions RoundTripOptions(SynthDatasetKind kind, int count) {
  SynthDatasetOptions o;
  o.kind = kind;
  o.count = count;
  o.seed = kSeed;
  return o;
}

void ExpectSameColors(const Frame& back, const Frame& expected) {
  ASSERT_EQ(back.size(), expected.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    ASSERT_EQ(back.colors[i], expected.colors[i]) << "pixel " << i;
  }
}

// mOSD clouds are binary float32 with the label field: everything exact.
TEST(DatasetRoundTripTest, OsdFramesReadBackUnchanged) {
  sg::testing::ScratchDir dir;
  const SynthDatasetOptions o = RoundTripOptions(SynthDatasetKind::kOsd, 6);
  ASSERT_TRUE(WriteSynthDataset(o, dir.path().string()).ok());
  std::unique_ptr<DatasetReader> reader;
  ASSERT_TRUE(OpenOsdDataset(dir.path().string(), {}, &reader).ok());
  ASSERT_EQ(reader->size(), 6u);
  EXPECT_EQ(reader->name(), "osd-learn");
  for (int k = 0; k < 6; ++k) {
    SCOPED_TRACE(kPresets[k]);
    SceneSamplerOptions sampler;
    ASSERT_TRUE(OsdCategoryOptions(kPresets[k], &sampler).ok());
    Frame expected, back;
    ASSERT_TRUE(
        MakeOsdLikeFrame(sampler, o.sensor, MixSeed(kSeed, k), &expected).ok());
    ASSERT_TRUE(reader->Read(k, &back).ok());
    EXPECT_EQ(back.id, "learn" + std::to_string(k));
    ASSERT_EQ(back.size(), expected.size());
    for (std::size_t i = 0; i < back.size(); ++i) {
      ASSERT_EQ(back.IsValid(i), expected.IsValid(i)) << i;
      if (expected.IsValid(i)) {
        ASSERT_EQ(back.points[i], expected.points[i]);
      }
    }
    ExpectSameColors(back, expected);
    const FrameGroundTruth& b = back.ground_truth;
    const FrameGroundTruth& e = expected.ground_truth;
    ASSERT_TRUE(b.part_labels && b.object_labels);
    EXPECT_EQ(b.part_labels->data(), e.part_labels->data());
    EXPECT_EQ(b.object_labels->data(), e.object_labels->data());
    EXPECT_EQ(b.background_part_labels, e.background_part_labels);
    EXPECT_EQ(b.background_object_labels, e.background_object_labels);
    EXPECT_EQ(b.category, OsdDatasetCategory(e.category));
    EXPECT_FALSE(b.category.empty());
  }
}

// Cornell TIFFs are float32 values of the default reader model, PNG colours
// and rectangles with two decimals.
TEST(DatasetRoundTripTest, CornellFramesReadBackWithTheDefaultModel) {
  sg::testing::ScratchDir dir;
  const SynthDatasetOptions o = RoundTripOptions(SynthDatasetKind::kCornell, 2);
  ASSERT_TRUE(WriteSynthDataset(o, dir.path().string()).ok());
  std::unique_ptr<DatasetReader> reader;
  ASSERT_TRUE(OpenCornellDataset(dir.path().string(), {}, &reader).ok());
  ASSERT_EQ(reader->size(), 2u);
  const CornellDepthModel& m = CornellOptions().depth_model;
  for (int k = 0; k < 2; ++k) {
    SceneSamplerOptions sampler = CornellSamplerOptions();
    sampler.intrinsics = {static_cast<float>(m.f_px),
                          static_cast<float>(m.f_px),
                          static_cast<float>(m.cx_px),
                          static_cast<float>(m.cy_px)};
    Frame expected, back;
    ASSERT_TRUE(MakeCornellLikeFrame(sampler, o.sensor, o.gripper,
                                     MixSeed(kSeed, k), &expected)
                    .ok());
    ASSERT_TRUE(reader->Read(k, &back).ok());
    EXPECT_EQ(back.id, k == 0 ? "pcd0000" : "pcd0001");
    EXPECT_EQ(back.intrinsics.fx_px, expected.intrinsics.fx_px);
    EXPECT_EQ(back.intrinsics.cx_px, expected.intrinsics.cx_px);
    EXPECT_EQ(back.intrinsics.cy_px, expected.intrinsics.cy_px);
    ASSERT_EQ(back.size(), expected.size());
    double max_error_m = 0;
    for (std::size_t i = 0; i < back.size(); ++i) {
      ASSERT_EQ(back.IsValid(i), expected.IsValid(i)) << i;
      if (!expected.IsValid(i)) continue;
      max_error_m = std::max(
          max_error_m,
          static_cast<double>((back.points[i] - expected.points[i]).norm()));
    }
    // float32 values near 1 m: 6e-8 m steps, amplified by the ray geometry.
    EXPECT_LT(max_error_m, 2e-5);
    ExpectSameColors(back, expected);
    const FrameGroundTruth& b = back.ground_truth;
    const FrameGroundTruth& e = expected.ground_truth;
    EXPECT_EQ(b.skipped_grasp_rectangles, 0);
    ASSERT_FALSE(e.positive_grasps.empty());
    for (const auto& [read, truth] :
         {std::pair(&b.positive_grasps, &e.positive_grasps),
          std::pair(&b.negative_grasps, &e.negative_grasps)}) {
      ASSERT_EQ(read->size(), truth->size());
      for (std::size_t r = 0; r < read->size(); ++r) {
        for (int c = 0; c < 4; ++c) {
          const Eigen::Vector2f d =
              (*read)[r].corners_px[c] - (*truth)[r].corners_px[c];
          ASSERT_LE(d.cwiseAbs().maxCoeff(), 0.005f + 1e-4f);  // "%.2f"
        }
      }
    }
  }
}

// WRGBD depth PNGs hold whole millimetres: z within 0.5 mm, x and y on the
// same pixel ray; boxes exact.
TEST(DatasetRoundTripTest, WrgbdFramesReadBackWithinOneMillimetreStep) {
  sg::testing::ScratchDir dir;
  const SynthDatasetOptions o = RoundTripOptions(SynthDatasetKind::kWrgbd, 2);
  ASSERT_TRUE(WriteSynthDataset(o, dir.path().string()).ok());
  std::unique_ptr<DatasetReader> reader;
  ASSERT_TRUE(OpenWrgbdDataset(dir.path().string(), {}, &reader).ok());
  ASSERT_EQ(reader->size(), 2u);
  int frames_with_boxes = 0;
  for (int k = 0; k < 2; ++k) {
    Frame expected, back;
    ASSERT_TRUE(MakeWrgbdLikeFrame(WrgbdSamplerOptions(), o.sensor,
                                   MixSeed(kSeed, k), &expected)
                    .ok());
    ASSERT_TRUE(reader->Read(k, &back).ok());
    EXPECT_EQ(back.id, "synthetic_1_" + std::to_string(k + 1));
    ASSERT_EQ(back.size(), expected.size());
    for (std::size_t i = 0; i < back.size(); ++i) {
      ASSERT_EQ(back.IsValid(i), expected.IsValid(i)) << i;
      if (!expected.IsValid(i)) continue;
      const Eigen::Vector3f& p = expected.points[i];
      const Eigen::Vector3f& q = back.points[i];
      ASSERT_NEAR(q.z(), p.z(), 0.5e-3f + 1e-6f) << i;
      const float scale = q.z() / p.z();  // same ray, other depth
      ASSERT_NEAR(q.x(), p.x() * scale, 1e-5f) << i;
      ASSERT_NEAR(q.y(), p.y() * scale, 1e-5f) << i;
    }
    ExpectSameColors(back, expected);
    const auto& b = back.ground_truth.boxes;
    const auto& e = expected.ground_truth.boxes;
    ASSERT_EQ(b.size(), e.size());
    for (std::size_t j = 0; j < b.size(); ++j) {
      EXPECT_EQ(b[j].category, e[j].category);
      EXPECT_EQ(b[j].instance, e[j].instance);
      EXPECT_EQ(b[j].top_px, e[j].top_px);
      EXPECT_EQ(b[j].bottom_px, e[j].bottom_px);
      EXPECT_EQ(b[j].left_px, e[j].left_px);
      EXPECT_EQ(b[j].right_px, e[j].right_px);
    }
    frames_with_boxes += !e.empty();
  }
  EXPECT_GT(frames_with_boxes, 0);
}

}  // namespace
}  // namespace sg::synth
