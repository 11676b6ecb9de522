// Fig. 6 plots boundary recall and under-segmentation error against the
// number of segments, one curve per method, each traced by the sweep of
// experiments/configs/fig6.yaml. A sweep whose parameter does not change
// the segment count draws a single point (quickshift.num_segments 200 and
// 800 once both gave 646 segments). This test runs every sweep point of the
// shipped config on a real osd-learn frame and asserts that the count is
// strictly monotone along each method's sweep, and that the baselines
// whose knob is a target count (quickshift, gbh) meet it.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/experiment_plan.h"
#include "tests/support/test_data.h"

namespace sg::experiments {
namespace {

struct SweepPoint {
  std::string value;  // the swept key's value
  int segments = 0;
};

bool StrictlyMonotone(const std::vector<SweepPoint>& points) {
  bool up = true, down = true;
  for (std::size_t k = 1; k < points.size(); ++k) {
    up = up && points[k].segments > points[k - 1].segments;
    down = down && points[k].segments < points[k - 1].segments;
  }
  return up || down;
}

std::string Describe(const std::vector<SweepPoint>& points) {
  std::ostringstream o;
  for (const SweepPoint& p : points) o << " " << p.value << "->" << p.segments;
  return o.str();
}

TEST(Fig6SweepTest, EverySweepMovesTheSegmentCountOnARealFrame) {
  SG_REQUIRE_SHARED_DATA(data);
  testing::ScratchDir scratch;
  ExperimentConfig config;
  ASSERT_TRUE(ReadExperimentConfig(std::string(SG_TEST_SOURCE_DIR) +
                                       "/experiments/configs/fig6.yaml",
                                   &config)
                  .ok());
  PlanOptions po;
  po.data_root = data.string();
  po.out_dir = scratch.path().string();
  std::ostringstream log;
  ExperimentPlan plan;
  const Status planned = MakeExperimentPlan(config, po, log, &plan);
  ASSERT_TRUE(planned.ok()) << planned.ToString();
  ASSERT_FALSE(plan.datasets[0].fallback) << "fig6 must run on osd-learn";
  const DatasetReader& reader = *plan.datasets[0].reader;
  std::size_t index = reader.size();
  for (std::size_t i = 0; i < reader.size(); ++i) {
    if (reader.FrameId(i) == "learn20") index = i;  // stacked boxes
  }
  ASSERT_LT(index, reader.size());
  Frame frame;
  ASSERT_TRUE(reader.Read(index, &frame).ok());

  std::vector<std::string> labels;
  std::map<std::string, std::vector<SweepPoint>> sweeps;
  for (const RunPlan& run : plan.runs) {
    ASSERT_EQ(run.sweep.size(), 1u) << run.dir_name << ": one axis per curve";
    PipelineResult result;
    const Status s = run.method->Run(frame, run.options, &result);
    ASSERT_TRUE(s.ok()) << run.dir_name << ": " << s.ToString();
    const int segments = result.segmentation.surfel_labels.CountSegments();
    if (sweeps.find(run.label) == sweeps.end()) labels.push_back(run.label);
    sweeps[run.label].push_back({run.sweep[0].second, segments});
    const std::string& key = run.sweep[0].first;
    if (key == "quickshift.num_segments" || key == "gbh.num_segments") {
      EXPECT_EQ(segments, std::stoi(run.sweep[0].second))
          << run.dir_name << ": " << result.segmentation.message;
    }
  }
  for (const std::string& label : labels) {
    const std::vector<SweepPoint>& points = sweeps[label];
    EXPECT_GE(points.size(), 3u) << label << ": a curve needs points";
    EXPECT_TRUE(StrictlyMonotone(points))
        << label << " (value->segments):" << Describe(points);
    std::printf("fig6-sweep | %s |%s\n", label.c_str(),
                Describe(points).c_str());
  }
}

}  // namespace
}  // namespace sg::experiments
