#include "eval/object_precision_recall.h"

#include <gtest/gtest.h>

#include "tests/eval/test_labels.h"

namespace sg::eval {
namespace {

using testing::MakeLabels;

// Objects 10 (3 px) and 20 (2 px) on table label 1.
const LabelImage kOprGt = MakeLabels({{10, 10, 10, 20, 20, 1}});
const LabelImage kOprSeg = MakeLabels({{5, 5, 6, 6, 6, 6}});

TEST(ObjectPrecisionRecallTest, KnownAnswer) {
  ObjectPrecisionRecallOptions options;
  options.background_gt_labels = {1};
  options.category = "boxes";
  ObjectPrecisionRecallResult r;
  ASSERT_TRUE(ComputeObjectPrecisionRecall(kOprGt, kOprSeg, options, &r).ok());
  ASSERT_EQ(r.objects.size(), 2u);
  // Object 10: best segment 5 (2 px of 2) -> P = 1, R = 2/3.
  EXPECT_EQ(r.objects[0].gt_label, 10);
  EXPECT_EQ(r.objects[0].segment, 5);
  EXPECT_DOUBLE_EQ(r.objects[0].precision, 1.0);
  EXPECT_DOUBLE_EQ(r.objects[0].recall, 2.0 / 3.0);
  // Object 20: segment 6 has 4 px, incl. one table and one object-10 pixel.
  EXPECT_EQ(r.objects[1].segment, 6);
  EXPECT_EQ(r.objects[1].segment_pixels, 4u);
  EXPECT_DOUBLE_EQ(r.objects[1].precision, 0.5);
  EXPECT_DOUBLE_EQ(r.objects[1].recall, 1.0);
  EXPECT_DOUBLE_EQ(r.mean_precision, 0.75);
  EXPECT_DOUBLE_EQ(r.mean_recall, 5.0 / 6.0);
  EXPECT_EQ(r.category, "boxes");
}

TEST(ObjectPrecisionRecallTest, UnsegmentedPixelsCostRecall) {
  const LabelImage seg = MakeLabels({{5, 0, 0, 0, 0, 0}});
  ObjectPrecisionRecallOptions options;
  options.background_gt_labels = {1};
  ObjectPrecisionRecallResult r;
  ASSERT_TRUE(ComputeObjectPrecisionRecall(kOprGt, seg, options, &r).ok());
  EXPECT_DOUBLE_EQ(r.objects[0].precision, 1.0);
  EXPECT_DOUBLE_EQ(r.objects[0].recall, 1.0 / 3.0);
  EXPECT_EQ(r.objects[1].segment, kUnlabeled);  // nothing touches object 20
  EXPECT_DOUBLE_EQ(r.objects[1].precision, 0.0);
  EXPECT_DOUBLE_EQ(r.objects[1].recall, 0.0);
}

TEST(ObjectPrecisionRecallTest, TiesGoToTheLowestSegmentLabel) {
  ObjectPrecisionRecallResult r;
  ASSERT_TRUE(ComputeObjectPrecisionRecall(MakeLabels({{10, 10}}),
                                           MakeLabels({{7, 3}}),
                                           ObjectPrecisionRecallOptions(), &r)
                  .ok());
  EXPECT_EQ(r.objects[0].segment, 3);
}

TEST(ObjectPrecisionRecallTest, PicksLevelFromFrameGroundTruth) {
  FrameGroundTruth gt;
  gt.part_labels = MakeLabels({{21, 22, 1}});  // object 2 in two parts
  gt.object_labels = MakeLabels({{2, 2, 9}});
  gt.background_part_labels = {1};
  gt.background_object_labels = {9};
  gt.category = "occluded";
  const LabelImage seg = MakeLabels({{4, 4, 5}});
  ObjectPrecisionRecallResult part, object;
  ASSERT_TRUE(
      ComputeObjectPrecisionRecall(gt, GtLevel::kPart, seg, &part).ok());
  ASSERT_TRUE(
      ComputeObjectPrecisionRecall(gt, GtLevel::kObject, seg, &object).ok());
  ASSERT_EQ(part.objects.size(), 2u);
  EXPECT_DOUBLE_EQ(part.mean_precision, 0.5);  // segment 4 spans both parts
  EXPECT_DOUBLE_EQ(part.mean_recall, 1.0);
  ASSERT_EQ(object.objects.size(), 1u);
  EXPECT_DOUBLE_EQ(object.mean_precision, 1.0);
  EXPECT_EQ(object.category, "occluded");
  gt.object_labels.reset();
  EXPECT_EQ(
      ComputeObjectPrecisionRecall(gt, GtLevel::kObject, seg, &object).code(),
      StatusCode::kFailedPrecondition);
}

TEST(ObjectPrecisionRecallTest, SummarizesOverObjectsAndCategories) {
  ObjectPrecisionRecallResult a, b, c;
  a.category = "boxes";
  a.objects = {ObjectMatch{}, ObjectMatch{}};
  a.objects[0].precision = 1.0;
  a.objects[0].recall = 1.0;
  a.objects[1].precision = 0.5;
  a.objects[1].recall = 0.0;
  a.mean_precision = 0.75;
  a.mean_recall = 0.5;
  b.category = "cylinders";
  b.objects = {ObjectMatch{}};
  b.objects[0].precision = 0.0;
  b.objects[0].recall = 0.5;
  b.mean_precision = 0.0;
  b.mean_recall = 0.5;
  c = b;
  c.category.clear();
  PrecisionRecallSummary overall;
  std::vector<PrecisionRecallSummary> per_category;
  ASSERT_TRUE(
      SummarizeObjectPrecisionRecall({a, b, c}, &overall, &per_category).ok());
  EXPECT_EQ(overall.frames, 3);
  EXPECT_EQ(overall.objects, 4);
  EXPECT_DOUBLE_EQ(overall.mean_precision, 1.5 / 4.0);
  EXPECT_DOUBLE_EQ(overall.mean_recall, 2.0 / 4.0);
  EXPECT_DOUBLE_EQ(overall.frame_mean_precision, 0.75 / 3.0);
  ASSERT_EQ(per_category.size(), 2u);
  EXPECT_EQ(per_category[0].category, "boxes");
  EXPECT_DOUBLE_EQ(per_category[0].mean_precision, 0.75);
  EXPECT_EQ(per_category[1].category, "cylinders");
  EXPECT_EQ(per_category[1].objects, 1);
  EXPECT_FALSE(
      SummarizeObjectPrecisionRecall({}, &overall, &per_category).ok());
}

TEST(ObjectPrecisionRecallTest, RejectsBadInputs) {
  ObjectPrecisionRecallResult r;
  const ObjectPrecisionRecallOptions ok;
  EXPECT_FALSE(
      ComputeObjectPrecisionRecall(LabelImage(), kOprSeg, ok, &r).ok());
  EXPECT_FALSE(
      ComputeObjectPrecisionRecall(kOprGt, LabelImage(3, 2), ok, &r).ok());
  EXPECT_FALSE(ComputeObjectPrecisionRecall(kOprGt, kOprSeg, ok, nullptr).ok());
  ObjectPrecisionRecallOptions all_background;
  all_background.background_gt_labels = {1, 10, 20};
  EXPECT_EQ(
      ComputeObjectPrecisionRecall(kOprGt, kOprSeg, all_background, &r).code(),
      StatusCode::kFailedPrecondition);
  ObjectPrecisionRecallOptions bad;
  bad.background_gt_labels = {0};
  EXPECT_FALSE(ComputeObjectPrecisionRecall(kOprGt, kOprSeg, bad, &r).ok());
}

}  // namespace
}  // namespace sg::eval
