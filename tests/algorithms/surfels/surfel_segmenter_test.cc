#include "algorithms/surfels/surfel_segmenter.h"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>

#include "tests/algorithms/surfels/scene_check.h"
#include "tests/support/analytic_scene.h"

namespace sg {
namespace {

using testing::MatchParts;
using testing::PartMatch;
using testing::TableView;

constexpr float kNoiseM = 0.0005f;

Frame BoxScene(float yaw_rad) {
  const TableView view;
  testing::Scene scene;
  scene.planes.push_back(testing::Table(view));
  scene.boxes.push_back(
      testing::BoxOnTable(view, {0.16f, 0.12f, 0.10f}, {0.0f, 0.0f}, yaw_rad));
  return testing::RenderScene(scene, 640, 480, kNoiseM);
}

Frame CylinderScene() {
  const TableView view;
  testing::Scene scene;
  scene.planes.push_back(testing::Table(view));
  scene.cylinders.push_back(testing::CylinderOnTable(view, 0.05f, 0.14f, {0.0f, 0.0f}));
  return testing::RenderScene(scene, 640, 480, kNoiseM);
}

void ExpectExactParts(const Frame& frame, int expected_parts) {
  SurfelSegmenter segmenter;
  SegmentationResult result;
  const Status status = segmenter.Segment(frame, &result);
  ASSERT_TRUE(status.ok()) << status.ToString();
  const PartMatch m = MatchParts(*frame.ground_truth.patch_labels, result.surfel_labels);
  EXPECT_EQ(m.parts, expected_parts) << m.detail;
  EXPECT_EQ(m.distinct_majorities, expected_parts) << m.detail;
  EXPECT_EQ(m.big_surfels, expected_parts) << m.detail << result.message;
  EXPECT_GT(m.worst_purity, 0.9) << m.detail << result.message;
  EXPECT_EQ(static_cast<int>(result.surfels.size()), result.surfel_labels.CountSegments());
}

TEST(SurfelSegmenterTest, BoxFaceOnGivesFrontTopAndTable) {
  ExpectExactParts(BoxScene(0.0f), 3);
}

TEST(SurfelSegmenterTest, BoxAt45DegreesGivesTwoSidesTopAndTable) {
  ExpectExactParts(BoxScene(std::numbers::pi_v<float> / 4), 4);
}

TEST(SurfelSegmenterTest, CylinderGivesSideCapAndTable) {
  ExpectExactParts(CylinderScene(), 3);
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

TEST(SurfelSegmenterTest, InvalidPixelsStayUnlabeledAndEveryValidOneIsCovered) {
  Frame frame = BoxScene(0.3f);
  // Punch a hole of invalid pixels into the table and the box.
  for (int v = 200; v < 260; ++v) {
    for (int u = 280; u < 300; ++u) {
      frame.points[static_cast<std::size_t>(v) * frame.width + u].setConstant(
          std::numeric_limits<float>::quiet_NaN());
    }
  }
  SurfelSegmenter segmenter;
  SegmentationResult result;
  ASSERT_TRUE(segmenter.Segment(frame, &result).ok());
  ASSERT_EQ(result.surfel_labels.width(), frame.width);
  ASSERT_EQ(result.surfel_labels.height(), frame.height);
  std::size_t labelled = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!frame.IsValid(i)) {
      EXPECT_EQ(result.surfel_labels[i], kUnlabeled) << i;
    }
    labelled += result.surfel_labels[i] != kUnlabeled;
  }
  EXPECT_GT(labelled, frame.CountValid() * 99 / 100);
  for (const Surfel& s : result.surfels) {
    EXPECT_FALSE(s.pixels.empty());
    EXPECT_FALSE(s.boundary.empty());
    EXPECT_LT(s.mean_normal.dot(s.centroid_m), 0.0f);  // faces the camera
    EXPECT_NEAR(s.plane.normal().norm(), 1.0f, 1e-4f);
    for (std::uint32_t i : s.pixels) ASSERT_EQ(result.surfel_labels[i], s.id);
  }
  EXPECT_FALSE(result.timings.empty());
  EXPECT_NE(result.message.find("refinement annealing"), std::string::npos);
}

TEST(SurfelSegmenterTest, SameInputSameOutput) {
  const Frame frame = CylinderScene();
  SurfelOptions options;
  options.refinement.acceptance = AcceptanceRule::kMetropolis;
  options.refinement.seed = 42;
  SurfelSegmenter a(options), b(options);
  SegmentationResult ra, rb;
  ASSERT_TRUE(a.Segment(frame, &ra).ok());
  ASSERT_TRUE(b.Segment(frame, &rb).ok());
  EXPECT_EQ(ra.surfel_labels.data(), rb.surfel_labels.data());
  EXPECT_EQ(ra.message, rb.message);
}

TEST(SurfelSegmenterTest, AllInvalidFrameFailsWithStatus) {
  const Frame frame = Frame::Allocate("nan", 64, 48);
  SurfelSegmenter segmenter;
  SegmentationResult result;
  const Status status = segmenter.Segment(frame, &result);
  EXPECT_EQ(status.code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(status.message().find("nan"), std::string::npos);
}

TEST(SurfelSegmenterTest, BadOptionsAndBadFramesFailWithStatus) {
  SurfelOptions options;
  options.sigma_px = 4;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("sigma"), std::string::npos);
  SegmentationResult result;
  EXPECT_EQ(SurfelSegmenter(options).Segment(BoxScene(0.0f), &result).code(),
            StatusCode::kInvalidArgument);
  Frame broken = Frame::Allocate("broken", 8, 8);
  broken.points.pop_back();
  EXPECT_EQ(SurfelSegmenter().Segment(broken, &result).code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(SurfelSegmenter().Segment(Frame{}, &result).code(),
            StatusCode::kInvalidArgument);
}

TEST(SurfelOptionsTest, DefaultsAreValidAndNamesParse) {
  EXPECT_TRUE(SurfelOptions{}.IsValid(nullptr));
  RefinementMethod m;
  EXPECT_TRUE(ParseRefinementMethod("none", &m));
  EXPECT_EQ(m, RefinementMethod::kNone);
  EXPECT_TRUE(ParseRefinementMethod(RefinementMethodName(RefinementMethod::kAnnealing), &m));
  EXPECT_EQ(m, RefinementMethod::kAnnealing);
  EXPECT_TRUE(ParseRefinementMethod("ceres", &m));
  EXPECT_EQ(m, RefinementMethod::kCeres);
  EXPECT_FALSE(ParseRefinementMethod("simplex", &m));
  RobustLoss loss;
  EXPECT_TRUE(ParseRobustLoss(RobustLossName(RobustLoss::kHuber), &loss));
  EXPECT_EQ(loss, RobustLoss::kHuber);
  EXPECT_FALSE(ParseRobustLoss("l2", &loss));
  AcceptanceRule r;
  EXPECT_TRUE(ParseAcceptanceRule("metropolis", &r));
  EXPECT_EQ(r, AcceptanceRule::kMetropolis);
  SurfelOptions bad;
  bad.refinement.num_bins = 1;
  EXPECT_FALSE(bad.IsValid(nullptr));
  bad = {};
  bad.comparator.threshold = 0;
  EXPECT_FALSE(bad.IsValid(nullptr));
  bad = {};
  bad.refinement.ceres.max_fit_points = 8;  // < min_fit_points
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("refinement.ceres.max_fit_points"), std::string::npos) << why;
  bad = {};
  bad.refinement.ceres.inlier_residual = 0;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("refinement.ceres.inlier_residual"), std::string::npos) << why;
}

}  // namespace
}  // namespace sg
