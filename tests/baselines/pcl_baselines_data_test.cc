// The PCL baselines on real frames of ../shared/data/osd-learn (every fifth
// of the 45 mOSD frames, learn2, learn7, ..., learn42: 3 boxes, 2 stacked,
// 2 occluded, 2 cylindric; the full split is the Table 2 experiment,
// experiments/configs/table2_osd), beside the paper's method, printed:
//   OsdObjectPrecisionRecall  lccp, cpc, tabletop, surfelgrasp: OSD object
//                             precision / recall at object and part level,
//                             overall and per category, median ms / frame;
//   OsdVccsBoundaries         vccs at several seed resolutions and the
//                             paper's surfels: 3D boundary recall and
//                             under-segmentation against the part-level GT.
// Skips when the data are absent. The thresholds are regression floors
// below the measured values (paper/method_notes.md has the numbers).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <memory>

#include "algorithms/pipeline.h"
#include "baselines/pcl_supervoxels.h"
#include "baselines/tabletop.h"
#include "datasets/osd.h"
#include "eval/boundary_recall.h"
#include "eval/object_precision_recall.h"
#include "eval/undersegmentation.h"
#include "tests/support/test_data.h"

namespace sg::baselines {
namespace {

using SegmentFn = std::function<Status(const Frame&, SegmentationResult*)>;

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

SegmentFn PaperMethod() {
  return [](const Frame& f, SegmentationResult* seg) {
    MethodOptions o;
    o.run_grasping = false;
    PipelineResult r;
    SG_RETURN_IF_ERROR(SurfelGraspPipeline().Run(f, o, &r));
    *seg = std::move(r.segmentation);
    return Status::Ok();
  };
}

template <typename S>
SegmentFn Baseline(S segmenter) {
  return [segmenter](const Frame& f, SegmentationResult* seg) mutable {
    return segmenter.Segment(f, seg);
  };
}

struct Scores {
  std::vector<eval::ObjectPrecisionRecallResult> part, object;
  std::vector<double> ms;
  eval::PrecisionRecallSummary all_part, all_object;
  std::vector<eval::PrecisionRecallSummary> cats_part, cats_object;
};

std::unique_ptr<DatasetReader> OpenOsdLearn(const std::filesystem::path& d) {
  std::unique_ptr<DatasetReader> reader;
  const Status open = OpenOsdDataset((d / "osd-learn").string(), {}, &reader);
  EXPECT_TRUE(open.ok()) << open.ToString();
  return reader;
}

// The frames the tests run on: learnK with K = 2 (mod 5), chosen by rule
// (not by score) to keep the suite under ~10 s while covering every
// category. Every frame is still opened (the reader must list all 45).
bool InTestSubset(const std::string& frame_id) {
  int k = -1;
  return std::sscanf(frame_id.c_str(), "learn%d", &k) == 1 && k % 5 == 2;
}

void Score(const Frame& f, const SegmentationResult& seg, Scores* s) {
  s->ms.push_back(TotalMs(seg.timings));
  for (auto [level, out] : {std::pair{eval::GtLevel::kPart, &s->part},
                            std::pair{eval::GtLevel::kObject, &s->object}}) {
    eval::ObjectPrecisionRecallResult pr;
    const Status e = eval::ComputeObjectPrecisionRecall(
        f.ground_truth, level, seg.object_labels, &pr);
    ASSERT_TRUE(e.ok()) << f.id << ": " << e.ToString();
    out->push_back(pr);
  }
}

void Summarize(Scores* s) {
  ASSERT_TRUE(eval::SummarizeObjectPrecisionRecall(s->part, &s->all_part,
                                                   &s->cats_part)
                  .ok());
  ASSERT_TRUE(eval::SummarizeObjectPrecisionRecall(s->object, &s->all_object,
                                                   &s->cats_object)
                  .ok());
}

void PrintRow(const char* method, const char* category,
              const eval::PrecisionRecallSummary& o,
              const eval::PrecisionRecallSummary& p, double ms) {
  std::printf("| %-11s | %-17s | %6.2f | %6.2f | %6.2f | %6.2f | %8.0f |\n",
              method, category, 100 * o.mean_precision, 100 * o.mean_recall,
              100 * p.mean_precision, 100 * p.mean_recall, ms);
}

TEST(PclBaselinesDataTest, OsdObjectPrecisionRecall) {
  SG_REQUIRE_SHARED_DATA(data);
  const std::unique_ptr<DatasetReader> reader = OpenOsdLearn(data);
  ASSERT_TRUE(reader != nullptr);
  ASSERT_EQ(reader->size(), 45u);
  const std::vector<std::pair<const char*, SegmentFn>> methods = {
      {"surfelgrasp", PaperMethod()},
      {"lccp", Baseline(LccpSegmenter())},
      {"cpc", Baseline(CpcSegmenter())},
      {"tabletop", Baseline(TabletopSegmenter())}};
  std::vector<Scores> scores(methods.size());
  std::size_t frames = 0;
  for (std::size_t i = 0; i < reader->size(); ++i) {
    if (!InTestSubset(reader->FrameId(i))) continue;
    ++frames;
    Frame frame;
    ASSERT_TRUE(reader->Read(i, &frame).ok()) << reader->FrameId(i);
    for (std::size_t m = 0; m < methods.size(); ++m) {
      SegmentationResult seg;
      const Status s = methods[m].second(frame, &seg);
      ASSERT_TRUE(s.ok()) << methods[m].first << " " << frame.id << ": "
                          << s.ToString();
      Score(frame, seg, &scores[m]);
    }
  }
  ASSERT_EQ(frames, 9u);
  std::printf(
      "osd-learn, %zu frames (learn2, 7, ..., 42): OSD precision / recall "
      "(%%), object and part level; median wall ms per frame\n"
      "| method      | category          | obj P  | obj R  | part P | part R "
      "| ms/frame |\n",
      frames);
  for (std::size_t m = 0; m < methods.size(); ++m) {
    Scores& s = scores[m];
    Summarize(&s);
    const double ms = Median(s.ms);
    PrintRow(methods[m].first, "all", s.all_object, s.all_part, ms);
    for (std::size_t c = 0; c < s.cats_object.size(); ++c) {
      PrintRow(methods[m].first, s.cats_object[c].category.c_str(),
               s.cats_object[c], s.cats_part[c], ms);
    }
  }
  // Measured on these 9 frames (object level, %): lccp 98.62 / 90.32, cpc
  // 98.62 / 90.32, tabletop 80.00 / 91.77 (its stacked-box frames: 40.00 /
  // 97.62). On all 45: lccp 98.52 / 88.79, cpc 99.36 / 88.54, tabletop
  // 89.28 / 90.95.
  for (std::size_t m : {1, 2}) {
    EXPECT_GT(scores[m].all_object.mean_precision, 0.95) << methods[m].first;
    EXPECT_GT(scores[m].all_object.mean_recall, 0.85) << methods[m].first;
  }
  EXPECT_GT(scores[3].all_object.mean_precision, 0.75);
  EXPECT_GT(scores[3].all_object.mean_recall, 0.85);
}

TEST(PclBaselinesDataTest, OsdVccsBoundaries) {
  SG_REQUIRE_SHARED_DATA(data);
  const std::unique_ptr<DatasetReader> reader = OpenOsdLearn(data);
  ASSERT_TRUE(reader != nullptr);
  const std::vector<float> seeds_m = {0.015f, 0.03f, 0.05f, 0.1f};
  std::vector<std::pair<std::string, SegmentFn>> methods;
  methods.emplace_back("surfelgrasp", PaperMethod());
  for (float seed : seeds_m) {
    VccsOptions o;
    o.seed_resolution_m = seed;
    char name[32];
    std::snprintf(name, sizeof(name), "vccs %.3f m", seed);
    methods.emplace_back(name, Baseline(VccsSegmenter(o)));
  }
  struct Acc {
    std::vector<double> segments, br, ue, ue_np, ms;
  };
  std::vector<Acc> acc(methods.size());
  std::size_t frames = 0;
  for (std::size_t i = 0; i < reader->size(); ++i) {
    if (!InTestSubset(reader->FrameId(i))) continue;
    ++frames;
    Frame f;
    ASSERT_TRUE(reader->Read(i, &f).ok()) << reader->FrameId(i);
    const LabelImage& gt = *f.ground_truth.part_labels;
    eval::BoundaryRecallOptions bo;
    bo.background_gt_labels = f.ground_truth.background_part_labels;
    eval::UndersegmentationOptions uo;
    uo.background_gt_labels = f.ground_truth.background_part_labels;
    for (std::size_t m = 0; m < methods.size(); ++m) {
      SegmentationResult seg;
      const Status s = methods[m].second(f, &seg);
      ASSERT_TRUE(s.ok()) << methods[m].first << " " << f.id << ": "
                          << s.ToString();
      eval::BoundaryRecallResult br;
      eval::UndersegmentationResult ue;
      ASSERT_TRUE(
          eval::ComputeBoundaryRecall3d(f, gt, seg.surfel_labels, bo, &br)
              .ok());
      ASSERT_TRUE(
          eval::ComputeUndersegmentation3d(f, gt, seg.surfel_labels, uo, &ue)
              .ok());
      acc[m].segments.push_back(br.segment_count);
      acc[m].br.push_back(br.recall);
      acc[m].ue.push_back(ue.error);
      acc[m].ue_np.push_back(ue.np_error);
      acc[m].ms.push_back(TotalMs(seg.timings));
    }
  }
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / v.size();
  };
  std::printf(
      "osd-learn, %zu frames (learn2, 7, ..., 42), part-level GT (table "
      "merged): 3D boundary recall (tau 5 mm), under-segmentation UE (Papon) "
      "and UE_np\n"
      "| method         | segments | BR 3D | UE 3D | UE_np 3D | ms/frame |\n",
      frames);
  for (std::size_t m = 0; m < methods.size(); ++m) {
    std::printf("| %-14s | %8.0f | %5.3f | %5.3f | %8.3f | %8.0f |\n",
                methods[m].first.c_str(), mean(acc[m].segments),
                mean(acc[m].br), mean(acc[m].ue), mean(acc[m].ue_np),
                Median(acc[m].ms));
  }
  ASSERT_EQ(frames, 9u);
  // Finer seeds: more supervoxels and higher boundary recall (measured on
  // these 9 frames: 1665 vs 166 segments, BR 0.953 vs 0.918).
  EXPECT_GT(mean(acc[1].segments), mean(acc.back().segments));
  EXPECT_GT(mean(acc[1].br), mean(acc.back().br));
}

}  // namespace
}  // namespace sg::baselines
