// Measurement on real mOSD frames (../shared/data/osd-learn): the three
// over-segmentation baselines at about the surfels' segment count, with
// the Fig. 6 metrics (3D boundary recall, 3D under-segmentation error,
// eval/). The numbers are printed (paper/method_notes.md, "Baselines");
// asserted are only that each runs, meets its count and scores a sane
// recall (quick shift on learn0 only: it is the slow one). Skips when the
// data are absent.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "datasets/osd.h"
#include "eval/boundary_recall.h"
#include "eval/undersegmentation.h"
#include "experiments/method_registry.h"
#include "tests/support/test_data.h"

namespace sg::experiments {
namespace {

struct Scores {
  int segments = 0;
  double recall = 0.0, error = 0.0;
};

Scores Score(const Frame& f, const LabelImage& seg) {
  const FrameGroundTruth& gt = f.ground_truth;
  eval::BoundaryRecallOptions br;
  br.background_gt_labels = gt.background_part_labels;
  eval::UndersegmentationOptions ue;
  ue.background_gt_labels = gt.background_part_labels;
  eval::BoundaryRecallResult b;
  eval::UndersegmentationResult u;
  Scores s;
  EXPECT_TRUE(eval::ComputeBoundaryRecall3d(f, *gt.part_labels, seg, br, &b).ok());
  EXPECT_TRUE(eval::ComputeUndersegmentation3d(f, *gt.part_labels, seg, ue, &u).ok());
  s.segments = seg.CountSegments();
  s.recall = b.recall;
  s.error = u.error;
  return s;
}

Scores RunMethod(const std::string& name, const Frame& f, const RunOptions& o) {
  std::unique_ptr<Method> m;
  EXPECT_TRUE(CreateMethod(name, &m).ok());
  PipelineResult r;
  const Status s = m->Run(f, o, &r);
  EXPECT_TRUE(s.ok()) << name << ": " << s.ToString();
  if (!s.ok()) return {};
  return Score(f, r.segmentation.surfel_labels);
}

TEST(SuperpixelOsdTest, BaselinesAtTheSurfelsSegmentCount) {
  SG_REQUIRE_SHARED_DATA(data);
  std::unique_ptr<DatasetReader> reader;
  ASSERT_TRUE(OpenOsdDataset((data / "osd-learn").string(), {}, &reader).ok());
  for (const char* id : {"learn0", "learn20", "learn36"}) {
    std::size_t index = reader->size();
    for (std::size_t i = 0; i < reader->size(); ++i) {
      if (reader->FrameId(i) == id) index = i;
    }
    ASSERT_LT(index, reader->size()) << id;
    Frame f;
    ASSERT_TRUE(reader->Read(index, &f).ok()) << id;
    const Scores surfels = RunMethod("surfelgrasp", f, RunOptions{});
    std::printf("superpixel-osd | %s | surfelgrasp | %d segments | BR %.3f | UE %.3f\n",
                id, surfels.segments, surfels.recall, surfels.error);
    ASSERT_GT(surfels.segments, 0);
    // At the surfels' count (coarse: the paper's surfels are whole faces)
    // and at a finer count of the Fig. 6 sweep.
    for (int n : {surfels.segments, 300}) {
      RunOptions o;
      o.baselines.slic.region_size_px =
          std::max(2, static_cast<int>(std::lround(std::sqrt(f.size() / double(n)))));
      o.baselines.quickshift.kernel_size = 3.0;
      o.baselines.quickshift.max_dist = 20.0;
      o.baselines.quickshift.num_segments = n;
      o.baselines.gbh.num_segments = n;
      for (const char* name : {"slic", "quickshift", "gbh"}) {
        if (std::string(name) == "quickshift" && n < 100) continue;  // tau too small
        // Quick shift (VLFeat, 3-6 s a run on a 640x480 frame: 75 % of this
        // test's time on three frames) on learn0 only, both channels,
        // asserted like the others; slic and gbh on all three frames.
        if (std::string(name) == "quickshift" && std::string(id) != "learn0")
          continue;
        for (auto channels : {baselines::FeatureChannels::kLab,
                              baselines::FeatureChannels::kLabDepthNormals}) {
          o.baselines.slic.features.channels = channels;
          o.baselines.quickshift.features.channels = channels;
          o.baselines.gbh.features.channels = channels;
          const Scores s = RunMethod(name, f, o);
          std::printf("superpixel-osd | %s | %s %s | target %d | %d segments | BR %.3f | "
                      "UE %.3f\n",
                      id, name, baselines::FeatureChannelsName(channels), n, s.segments,
                      s.recall, s.error);
          if (n < 100) continue;
          EXPECT_GT(s.recall, 0.3) << id << " " << name;
          EXPECT_GT(s.segments, n / 3) << id << " " << name;
          EXPECT_LT(s.segments, 3 * n) << id << " " << name;
        }
      }
    }
  }
}

}  // namespace
}  // namespace sg::experiments
