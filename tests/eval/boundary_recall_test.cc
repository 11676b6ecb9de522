#include "eval/boundary_recall.h"

#include <gtest/gtest.h>

#include "tests/eval/test_labels.h"

namespace sg::eval {
namespace {

using testing::MakeGridPoints;
using testing::MakeLabels;

// GT boundary at u = 2, 3; segmentation boundary one pixel right (u = 3, 4).
const LabelImage kBrGt = MakeLabels({{1, 1, 1, 2, 2, 2}});
const LabelImage kBrSeg = MakeLabels({{1, 1, 1, 1, 2, 2}});

TEST(BoundaryRecall2dTest, CountsGtBoundaryPixelsWithinTolerance) {
  BoundaryRecallOptions options;
  options.tolerance_px = 0.0f;
  BoundaryRecallResult r;
  ASSERT_TRUE(ComputeBoundaryRecall2d(kBrGt, kBrSeg, options, &r).ok());
  EXPECT_EQ(r.gt_boundary_pixels, 2u);
  EXPECT_EQ(r.seg_boundary_pixels, 2u);
  EXPECT_EQ(r.recalled_pixels, 1u);  // u = 3 only
  EXPECT_DOUBLE_EQ(r.recall, 0.5);
  EXPECT_EQ(r.segment_count, 2);
  options.tolerance_px = 1.0f;
  ASSERT_TRUE(ComputeBoundaryRecall2d(kBrGt, kBrSeg, options, &r).ok());
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
}

TEST(BoundaryRecall2dTest, UsesEuclideanPixelDistance) {
  // GT boundary pixel (0, 0)/(1, 0); segmentation boundary 2 rows down and
  // 1 column right of (0, 0): distance sqrt(5) = 2.236 px.
  const LabelImage gt = MakeLabels({{1, 2, 2}, {1, 1, 1}, {1, 1, 1}});
  const LabelImage seg = MakeLabels({{5, 5, 5}, {5, 5, 5}, {5, 5, 6}});
  BoundaryRecallOptions options;
  options.tolerance_px = 2.0f;
  BoundaryRecallResult r;
  ASSERT_TRUE(ComputeBoundaryRecall2d(gt, seg, options, &r).ok());
  // GT boundary: (0,0), (1,0), (2,0), (1,1), (2,1). Segmentation boundary:
  // (2,2), (1,2), (2,1). Distances: (0,0) sqrt5, (1,0) 2, (2,0) 1, (1,1) 1,
  // (2,1) 0.
  EXPECT_EQ(r.gt_boundary_pixels, 5u);
  EXPECT_EQ(r.recalled_pixels, 4u);
  options.tolerance_px = 2.25f;
  ASSERT_TRUE(ComputeBoundaryRecall2d(gt, seg, options, &r).ok());
  EXPECT_EQ(r.recalled_pixels, 5u);
}

TEST(BoundaryRecall2dTest, BackgroundLabelsMergeOrAreIgnored) {
  const LabelImage gt = MakeLabels({{1, 1, 2, 2, 3, 3}});
  const LabelImage seg = MakeLabels({{5, 5, 5, 5, 6, 6}});
  BoundaryRecallOptions options;
  options.tolerance_px = 0.0f;
  BoundaryRecallResult r;
  ASSERT_TRUE(ComputeBoundaryRecall2d(gt, seg, options, &r).ok());
  EXPECT_DOUBLE_EQ(r.recall, 0.5);  // 1|2 border is missed
  options.background_gt_labels = {1, 2};
  ASSERT_TRUE(ComputeBoundaryRecall2d(gt, seg, options, &r).ok());
  EXPECT_EQ(r.gt_boundary_pixels, 2u);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
  options.ignore_background = true;  // only region 3 is left: no boundary
  EXPECT_EQ(ComputeBoundaryRecall2d(gt, seg, options, &r).code(),
            StatusCode::kFailedPrecondition);
}

TEST(BoundaryRecall2dTest, NoSegmentationBoundaryRecallsNothing) {
  BoundaryRecallResult r;
  ASSERT_TRUE(ComputeBoundaryRecall2d(kBrGt, MakeLabels({{4, 4, 4, 4, 4, 4}}),
                                      BoundaryRecallOptions(), &r)
                  .ok());
  EXPECT_EQ(r.seg_boundary_pixels, 0u);
  EXPECT_DOUBLE_EQ(r.recall, 0.0);
}

TEST(BoundaryRecall3dTest, ToleranceIsInMetres) {
  const auto points = MakeGridPoints(6, 1, 0.01f, 1.0f);
  BoundaryRecallOptions options;
  options.tolerance_m = 0.005f;
  BoundaryRecallResult r;
  ASSERT_TRUE(ComputeBoundaryRecall3d(points, kBrGt, kBrSeg, options, &r).ok());
  EXPECT_DOUBLE_EQ(r.recall, 0.5);  // u = 2 is 1 cm from the nearest
  options.tolerance_m = 0.011f;
  ASSERT_TRUE(ComputeBoundaryRecall3d(points, kBrGt, kBrSeg, options, &r).ok());
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
}

TEST(BoundaryRecall3dTest, DepthJumpSeparatesPixelNeighbours) {
  // Pixels u >= 3 lie 1 m further away: the segmentation boundary is one
  // pixel from GT boundary u = 2 in the image but ~1 m away in 3D.
  auto points = MakeGridPoints(6, 1, 0.01f, 1.0f);
  for (int u = 3; u < 6; ++u) points[u].z() = 2.0f;
  BoundaryRecallOptions options;
  options.tolerance_m = 0.011f;
  options.tolerance_px = 1.0f;
  BoundaryRecallResult r3, r2;
  ASSERT_TRUE(
      ComputeBoundaryRecall3d(points, kBrGt, kBrSeg, options, &r3).ok());
  ASSERT_TRUE(ComputeBoundaryRecall2d(kBrGt, kBrSeg, options, &r2).ok());
  EXPECT_DOUBLE_EQ(r3.recall, 0.5);
  EXPECT_DOUBLE_EQ(r2.recall, 1.0);
}

TEST(BoundaryRecall3dTest, InvalidPointsTakeNoPart) {
  auto points = MakeGridPoints(6, 1, 0.01f, 1.0f);
  points[4] = testing::NanPoint();  // removes seg boundary pixel u = 4
  BoundaryRecallOptions options;
  options.tolerance_m = 0.011f;
  BoundaryRecallResult r;
  ASSERT_TRUE(ComputeBoundaryRecall3d(points, kBrGt, kBrSeg, options, &r).ok());
  // u = 3 (label 1) now has only label-1 or invalid neighbours, so the
  // segmentation has no boundary left and nothing is recalled.
  EXPECT_EQ(r.seg_boundary_pixels, 0u);
  EXPECT_EQ(r.gt_boundary_pixels, 2u);
  EXPECT_DOUBLE_EQ(r.recall, 0.0);
}

TEST(BoundaryRecall3dTest, FrameOverloadMatchesPointOverload) {
  Frame frame = Frame::Allocate("osd_like", 6, 1);
  frame.points = MakeGridPoints(6, 1, 0.01f, 1.0f);
  BoundaryRecallResult r;
  ASSERT_TRUE(
      ComputeBoundaryRecall3d(frame, kBrGt, kBrSeg, BoundaryRecallOptions(), &r)
          .ok());
  EXPECT_DOUBLE_EQ(r.recall, 0.5);
  const Status bad = ComputeBoundaryRecall3d(
      Frame::Allocate("x", 5, 1), kBrGt, kBrSeg, BoundaryRecallOptions(), &r);
  EXPECT_EQ(bad.code(), StatusCode::kInvalidArgument);
}

TEST(BoundaryRecallTest, RejectsBadInputs) {
  BoundaryRecallResult r;
  const BoundaryRecallOptions ok;
  EXPECT_FALSE(ComputeBoundaryRecall2d(LabelImage(), kBrSeg, ok, &r).ok());
  EXPECT_FALSE(ComputeBoundaryRecall2d(kBrGt, LabelImage(5, 1), ok, &r).ok());
  EXPECT_FALSE(ComputeBoundaryRecall2d(kBrGt, kBrSeg, ok, nullptr).ok());
  EXPECT_FALSE(ComputeBoundaryRecall3d(std::vector<Eigen::Vector3f>(), kBrGt,
                                       kBrSeg, ok, &r)
                   .ok());
  BoundaryRecallOptions bad;
  bad.tolerance_m = 0.0f;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_FALSE(ComputeBoundaryRecall3d(MakeGridPoints(6, 1, 0.01f, 1.0f), kBrGt,
                                       kBrSeg, bad, &r)
                   .ok());
  bad = ok;
  bad.tolerance_px = -1.0f;
  EXPECT_FALSE(ComputeBoundaryRecall2d(kBrGt, kBrSeg, bad, &r).ok());
}

}  // namespace
}  // namespace sg::eval
