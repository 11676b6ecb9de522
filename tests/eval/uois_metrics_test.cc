#include "eval/uois_metrics.h"

#include <gtest/gtest.h>

#include "tests/eval/test_labels.h"

namespace sg::eval {
namespace {

using testing::MakeLabels;

const LabelImage kUoisGt = MakeLabels({{1, 1, 1, 2, 2, 2}});
const LabelImage kUoisSeg = MakeLabels({{5, 5, 6, 6, 6, 0}});

UoisOptions WithTolerance(double fraction) {
  UoisOptions options;
  options.boundary_tolerance_fraction = fraction;
  return options;
}

TEST(UoisMetricsTest, OverlapScoresAfterHungarianMatching) {
  UoisResult r;
  ASSERT_TRUE(
      ComputeUoisMetrics(kUoisGt, kUoisSeg, WithTolerance(0.0), &r).ok());
  // F(1,5) = 0.8, F(1,6) = 1/3, F(2,6) = 2/3: match 1-5 and 2-6.
  ASSERT_EQ(r.objects.size(), 2u);
  EXPECT_EQ(r.objects[0].segment, 5);
  EXPECT_DOUBLE_EQ(r.objects[0].f_measure, 0.8);
  EXPECT_EQ(r.objects[1].segment, 6);
  EXPECT_NEAR(r.objects[1].f_measure, 2.0 / 3.0, 1e-12);
  // P = (2 + 2) / (2 + 3), R = 4 / 6.
  EXPECT_DOUBLE_EQ(r.overlap_precision, 0.8);
  EXPECT_DOUBLE_EQ(r.overlap_recall, 4.0 / 6.0);
  EXPECT_NEAR(r.overlap_f, 8.0 / 11.0, 1e-12);
  EXPECT_EQ(r.matched_objects, 2);
  EXPECT_EQ(r.detected_objects, 1);  // only F = 0.8 >= 0.75
  EXPECT_DOUBLE_EQ(r.detected_fraction, 0.5);
  EXPECT_EQ(r.gt_objects, 2);
  EXPECT_EQ(r.predicted_objects, 2);
}

TEST(UoisMetricsTest, BoundaryScoresDependOnTolerance) {
  // Boundaries: GT {u=2 of 1, u=3 of 2}; segments {u=1 of 5, u=2 and u=4
  // of 6}. Exact (r = 0): no pixel coincides with its matched boundary.
  UoisResult r;
  ASSERT_TRUE(
      ComputeUoisMetrics(kUoisGt, kUoisSeg, WithTolerance(0.0), &r).ok());
  EXPECT_EQ(r.boundary_tolerance_px, 0);
  EXPECT_DOUBLE_EQ(r.boundary_precision, 0.0);
  EXPECT_DOUBLE_EQ(r.boundary_recall, 0.0);
  EXPECT_DOUBLE_EQ(r.boundary_f, 0.0);
  // r = ceil(0.1 * sqrt(37)) = 1 px: every boundary pixel is matched.
  ASSERT_TRUE(
      ComputeUoisMetrics(kUoisGt, kUoisSeg, WithTolerance(0.1), &r).ok());
  EXPECT_EQ(r.boundary_tolerance_px, 1);
  EXPECT_DOUBLE_EQ(r.boundary_precision, 1.0);
  EXPECT_DOUBLE_EQ(r.boundary_recall, 1.0);
}

TEST(UoisMetricsTest, DefaultToleranceIsThreePixelsAtVga) {
  UoisResult r;
  ASSERT_TRUE(ComputeUoisMetrics(LabelImage(640, 480), LabelImage(640, 480),
                                 UoisOptions(), &r)
                  .ok());
  EXPECT_EQ(r.boundary_tolerance_px, 3);  // ceil(0.003 * 800) = 3
}

TEST(UoisMetricsTest, BackgroundIsNoObjectButCountsAsFalsePositive) {
  const LabelImage gt = MakeLabels({{1, 1, 9, 0}});
  const LabelImage seg = MakeLabels({{3, 3, 3, 3}});
  UoisOptions options;
  options.background_gt_labels = {9};
  UoisResult r;
  ASSERT_TRUE(ComputeUoisMetrics(gt, seg, options, &r).ok());
  EXPECT_EQ(r.gt_objects, 1);
  // Segment 3 has 3 evaluated pixels (the GT-0 pixel is ignored).
  EXPECT_DOUBLE_EQ(r.overlap_precision, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(r.overlap_recall, 1.0);
  EXPECT_DOUBLE_EQ(r.objects[0].f_measure, 0.8);
  EXPECT_EQ(r.detected_objects, 1);
}

TEST(UoisMetricsTest, DegenerateFramesFollowXieConventions) {
  UoisResult r;
  const LabelImage nothing(6, 1);
  ASSERT_TRUE(ComputeUoisMetrics(kUoisGt, nothing, UoisOptions(), &r).ok());
  EXPECT_DOUBLE_EQ(r.overlap_precision, 1.0);
  EXPECT_DOUBLE_EQ(r.overlap_recall, 0.0);
  EXPECT_DOUBLE_EQ(r.overlap_f, 0.0);
  EXPECT_DOUBLE_EQ(r.detected_fraction, 0.0);
  UoisOptions all_background;
  all_background.background_gt_labels = {1, 2};
  ASSERT_TRUE(ComputeUoisMetrics(kUoisGt, kUoisSeg, all_background, &r).ok());
  EXPECT_DOUBLE_EQ(r.overlap_precision, 0.0);
  EXPECT_DOUBLE_EQ(r.overlap_recall, 1.0);
  EXPECT_DOUBLE_EQ(r.boundary_f, 0.0);
  ASSERT_TRUE(ComputeUoisMetrics(kUoisGt, nothing, all_background, &r).ok());
  EXPECT_DOUBLE_EQ(r.overlap_f, 1.0);
  EXPECT_DOUBLE_EQ(r.detected_fraction, 1.0);
}

TEST(UoisMetricsTest, RejectsBadInputs) {
  UoisResult r;
  EXPECT_FALSE(
      ComputeUoisMetrics(LabelImage(), kUoisSeg, UoisOptions(), &r).ok());
  EXPECT_FALSE(
      ComputeUoisMetrics(kUoisGt, LabelImage(5, 1), UoisOptions(), &r).ok());
  EXPECT_FALSE(
      ComputeUoisMetrics(kUoisGt, kUoisSeg, UoisOptions(), nullptr).ok());
  UoisOptions bad;
  bad.detection_f_threshold = 0.0;
  EXPECT_FALSE(ComputeUoisMetrics(kUoisGt, kUoisSeg, bad, &r).ok());
  bad = WithTolerance(-0.1);
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
}

}  // namespace
}  // namespace sg::eval
