#include "eval/undersegmentation.h"

#include <gtest/gtest.h>

#include "tests/eval/test_labels.h"

namespace sg::eval {
namespace {

using testing::MakeGridPoints;
using testing::MakeLabels;

// GT: two 2x2 regions. Segment 1 (5 px) covers region 1 and leaks one pixel
// into region 2; segment 2 (3 px) lies inside region 2.
const LabelImage kUeGt = MakeLabels({{1, 1, 2, 2},  //
                                     {1, 1, 2, 2}});
const LabelImage kUeSeg = MakeLabels({{1, 1, 1, 2},  //
                                      {1, 1, 2, 2}});

TEST(Undersegmentation2dTest, KnownAnswer) {
  UndersegmentationResult r;
  ASSERT_TRUE(
      ComputeUndersegmentation2d(kUeGt, kUeSeg, UndersegmentationOptions(), &r)
          .ok());
  // Veksler/Papon: region 1 -> |s1| = 5; region 2 -> |s1| + |s2| = 8;
  // (13 - 8) / 8.
  EXPECT_DOUBLE_EQ(r.error, 5.0 / 8.0);
  // Neubert-Protzel: min(4, 1) + min(1, 4) + min(3, 0) = 2; 2 / 8.
  EXPECT_DOUBLE_EQ(r.np_error, 2.0 / 8.0);
  EXPECT_EQ(r.evaluated_pixels, 8u);
  EXPECT_EQ(r.gt_region_count, 2);
  EXPECT_EQ(r.segment_count, 2);
}

TEST(Undersegmentation2dTest, PerfectSegmentationHasZeroError) {
  UndersegmentationResult r;
  ASSERT_TRUE(
      ComputeUndersegmentation2d(kUeGt, kUeGt, UndersegmentationOptions(), &r)
          .ok());
  EXPECT_DOUBLE_EQ(r.error, 0.0);
  EXPECT_DOUBLE_EQ(r.np_error, 0.0);
}

TEST(Undersegmentation2dTest, OverlapFractionDropsSmallLeaks) {
  UndersegmentationOptions options;
  options.min_overlap_fraction = 0.25;  // 1 px of 5 is 20 %: not counted
  UndersegmentationResult r;
  ASSERT_TRUE(ComputeUndersegmentation2d(kUeGt, kUeSeg, options, &r).ok());
  EXPECT_DOUBLE_EQ(r.error, 0.0);
  EXPECT_DOUBLE_EQ(r.np_error, 2.0 / 8.0);  // N-P has no threshold
}

TEST(Undersegmentation2dTest, UnsegmentedPixelsLeaveN) {
  LabelImage seg = kUeSeg;
  seg.at(3, 1) = 0;
  UndersegmentationResult r;
  ASSERT_TRUE(
      ComputeUndersegmentation2d(kUeGt, seg, UndersegmentationOptions(), &r)
          .ok());
  EXPECT_EQ(r.evaluated_pixels, 7u);
  EXPECT_EQ(r.unsegmented_pixels, 1u);
  EXPECT_DOUBLE_EQ(r.error, (5.0 + 5.0 + 2.0 - 7.0) / 7.0);
  EXPECT_DOUBLE_EQ(r.np_error, 2.0 / 7.0);
}

TEST(Undersegmentation2dTest, BackgroundMergesIntoOneRegion) {
  // GT regions 1 and 2 are both table; one segment covering both is fine.
  const LabelImage gt = MakeLabels({{1, 1, 2, 2, 3, 3}});
  const LabelImage seg = MakeLabels({{4, 4, 4, 4, 5, 5}});
  UndersegmentationOptions options;
  UndersegmentationResult r;
  ASSERT_TRUE(ComputeUndersegmentation2d(gt, seg, options, &r).ok());
  EXPECT_DOUBLE_EQ(r.error, 4.0 / 6.0);  // (4 + 4 + 2 - 6) / 6
  options.background_gt_labels = {1, 2};
  ASSERT_TRUE(ComputeUndersegmentation2d(gt, seg, options, &r).ok());
  EXPECT_DOUBLE_EQ(r.error, 0.0);
  EXPECT_EQ(r.gt_region_count, 2);
  options.ignore_background = true;
  ASSERT_TRUE(ComputeUndersegmentation2d(gt, seg, options, &r).ok());
  EXPECT_EQ(r.evaluated_pixels, 2u);
  EXPECT_DOUBLE_EQ(r.error, 0.0);
}

TEST(Undersegmentation3dTest, CountsOnlyFinitePoints) {
  auto points = MakeGridPoints(4, 2, 0.01f, 1.0f);
  points[0] = testing::NanPoint();
  UndersegmentationResult r;
  ASSERT_TRUE(ComputeUndersegmentation3d(points, kUeGt, kUeSeg,
                                         UndersegmentationOptions(), &r)
                  .ok());
  // |s1| = 4, |s2| = 3, N = 7: (4 + 4 + 3 - 7) / 7; N-P (1 + 1 + 0) / 7.
  EXPECT_EQ(r.evaluated_pixels, 7u);
  EXPECT_DOUBLE_EQ(r.error, 4.0 / 7.0);
  EXPECT_DOUBLE_EQ(r.np_error, 2.0 / 7.0);
  Frame frame = Frame::Allocate("f", 4, 2);
  frame.points = points;
  UndersegmentationResult rf;
  ASSERT_TRUE(ComputeUndersegmentation3d(frame, kUeGt, kUeSeg,
                                         UndersegmentationOptions(), &rf)
                  .ok());
  EXPECT_DOUBLE_EQ(rf.error, r.error);
}

TEST(UndersegmentationTest, RejectsBadInputs) {
  UndersegmentationResult r;
  const UndersegmentationOptions ok;
  EXPECT_FALSE(ComputeUndersegmentation2d(LabelImage(), kUeSeg, ok, &r).ok());
  EXPECT_FALSE(
      ComputeUndersegmentation2d(kUeGt, LabelImage(4, 1), ok, &r).ok());
  EXPECT_FALSE(ComputeUndersegmentation2d(kUeGt, kUeSeg, ok, nullptr).ok());
  EXPECT_EQ(ComputeUndersegmentation2d(kUeGt, LabelImage(4, 2), ok, &r).code(),
            StatusCode::kFailedPrecondition);  // nothing segmented
  EXPECT_FALSE(ComputeUndersegmentation3d(MakeGridPoints(3, 2, 0.01f, 1.0f),
                                          kUeGt, kUeSeg, ok, &r)
                   .ok());
  UndersegmentationOptions bad;
  bad.min_overlap_fraction = 1.0;
  EXPECT_FALSE(ComputeUndersegmentation2d(kUeGt, kUeSeg, bad, &r).ok());
}

}  // namespace
}  // namespace sg::eval
