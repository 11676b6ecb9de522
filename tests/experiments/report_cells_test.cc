#include "experiments/report_cells.h"

#include <gtest/gtest.h>

namespace sg::experiments::report {
namespace {

TEST(ReportCellsTest, Cells) {
  EXPECT_EQ(FormatPercent(0.93456, 2), "93.46");
  EXPECT_EQ(FormatPercentCi(nullptr, 1), kNoValue);
  AggregateRow row;
  row.mean = 0.5;
  EXPECT_EQ(FormatPercentCi(&row, 1), "50.0");
  row.ci_low = 0.25;
  row.ci_high = 0.75;
  EXPECT_EQ(FormatPercentCi(&row, 0), "50 [25, 75]");
  RunDataset d;
  d.name = "synthosd";
  d.split = "learn";
  d.generated = true;
  EXPECT_EQ(DatasetCell(d), "synthosd-learn [generated]");
  RunData run;
  run.label = "slic";
  run.sweep = {{"slic.region_size_px", "20"}};
  run.frames = 3;
  EXPECT_EQ(MethodCell(run), "slic (slic.region_size_px=20)");
  EXPECT_EQ(FramesCell(run), "3");
}

TEST(ReportCellsTest, TitlesAndNotes) {
  EXPECT_EQ(Title("food_box"), "Food Box");
  EXPECT_EQ(FixedNumber(1.0 / 3.0, 3), "0.333");
  RunData run;
  run.dataset.name = "synthwrgbd";
  run.dataset.split = "scenes";
  run.dataset.fallback = true;
  run.dataset.generated = true;
  run.dataset.fallback_reason = "root 'rgbd-scenes' not found";
  run.dataset.frames_selected = 2;
  run.dataset.frames_total = 6;
  const std::vector<std::string> notes = DatasetNotes({&run, &run});
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("2 of 6 frames"), std::string::npos);
  EXPECT_NE(notes[0].find("GENERATED DATA"), std::string::npos);
  EXPECT_NE(notes[0].find("rgbd-scenes"), std::string::npos);
  EXPECT_EQ(ObjectsCell(run, "wrgbd_gt_boxes"), kNoValue);
  run.gt_objects["wrgbd_gt_boxes"] = 7;
  EXPECT_EQ(ObjectsCell(run, "wrgbd_gt_boxes"), "7");
}

}  // namespace
}  // namespace sg::experiments::report
