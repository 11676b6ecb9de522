#include "experiments/aggregate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace sg::experiments {
namespace {

using ::testing::HasSubstr;

const AggregateRow* Find(const std::vector<AggregateRow>& rows,
                         const std::string& metric, const std::string& group,
                         const std::string& over) {
  for (const AggregateRow& r : rows) {
    if (r.metric == metric && r.group == group && r.over == over) return &r;
  }
  return nullptr;
}

FrameRecord AggregateFrame(const std::string& id, std::size_t index,
                           const std::string& category, double br) {
  FrameRecord r;
  r.frame = id;
  r.index = index;
  r.category = category;
  r.metrics["boundary_recall_3d"] = br;
  return r;
}

ExperimentConfig Config() {
  ExperimentConfig c;
  c.bootstrap.resamples = 500;
  c.metric_options.cornell_folds = 2;
  return c;
}

TEST(AggregateTest, FramesPerCategoryAndFailures) {
  std::vector<FrameRecord> records = {AggregateFrame("a", 0, "boxes", 0.8),
                                      AggregateFrame("b", 1, "boxes", 0.6),
                                      AggregateFrame("c", 2, "cylindric", 1.0)};
  FrameRecord failed;
  failed.frame = "d";
  failed.index = 3;
  failed.ok = false;
  records.push_back(failed);
  std::vector<AggregateRow> rows;
  ASSERT_TRUE(ComputeAggregates(records, Config(), &rows).ok());
  const AggregateRow* all = Find(rows, "boundary_recall_3d", "all", "frames");
  ASSERT_NE(all, nullptr);
  EXPECT_EQ(all->n, 3u);
  EXPECT_NEAR(all->mean, 0.8, 1e-12);
  EXPECT_NEAR(all->stddev, 0.2, 1e-12);
  EXPECT_TRUE(all->has_ci);
  EXPECT_LE(all->ci_low, all->mean);
  const AggregateRow* boxes =
      Find(rows, "boundary_recall_3d", "category:boxes", "frames");
  ASSERT_NE(boxes, nullptr);
  EXPECT_NEAR(boxes->mean, 0.7, 1e-12);
  EXPECT_EQ(Find(rows, "undersegmentation_3d", "all", "frames"), nullptr);
  EXPECT_THAT(AggregateCsvLine(*all, 1),
              ::testing::StartsWith("boundary_recall_3d,all,frames,3,1,"
                                    "0.800000,0.200000,"));
  EXPECT_THAT(AggregateJson("r", records, rows),
              HasSubstr("\"n_failed\": 1,\n  \"failed_frames\": [\"d\"]"));
}

TEST(AggregateTest, OsdObjectsWrgbdBoxesAndCornellFolds) {
  std::vector<FrameRecord> records(4);
  for (int k = 0; k < 4; ++k) {
    records[k].frame = std::to_string(k);
    records[k].index = k;
    records[k].cornell.scored = true;
    records[k].metrics["cornell_point"] = k < 3;
  }
  records[0].osd_objects = {{"part", 21, 1, 0, 0, 0, 1.0, 0.5},
                            {"part", 22, 2, 0, 0, 0, 0.5, 0.5},
                            {"object", 2, 1, 0, 0, 0, 0.25, 0.5}};
  records[1].osd_objects = {{"part", 21, 1, 0, 0, 0, 0.0, 0.5}};
  records[0].wrgbd_boxes = {{"bowl", 1, 0.7, true}, {"cap", 1, 0.1, false}};
  records[1].wrgbd_boxes = {{"bowl", 2, 0.2, false}};
  std::vector<AggregateRow> rows;
  ASSERT_TRUE(ComputeAggregates(records, Config(), &rows).ok());
  const AggregateRow* p = Find(rows, "osd_part_precision", "all", "objects");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->n, 3u);
  EXPECT_NEAR(p->mean, 0.5, 1e-12);
  const AggregateRow* bowl =
      Find(rows, "wrgbd_detected", "category:bowl", "boxes");
  ASSERT_NE(bowl, nullptr);
  EXPECT_NEAR(bowl->mean, 0.5, 1e-12);
  const AggregateRow* avg =
      Find(rows, "wrgbd_category_average", "all", "categories");
  ASSERT_NE(avg, nullptr);
  EXPECT_EQ(avg->n, 2u);
  EXPECT_NEAR(avg->mean, 0.25, 1e-12);  // bowl 1/2, cap 0/1
  EXPECT_FALSE(avg->has_ci);
  const AggregateRow* folds =
      Find(rows, "cornell_point", "folds:image-wise", "folds");
  ASSERT_NE(folds, nullptr);
  EXPECT_EQ(folds->n, 2u);
  EXPECT_NEAR(folds->mean, 0.75, 1e-12);  // two folds of two images
  EXPECT_EQ(Find(rows, "cornell_point", "folds:object-wise", "folds"),
            nullptr);  // no object ids
}

}  // namespace
}  // namespace sg::experiments
