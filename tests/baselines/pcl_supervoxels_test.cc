#include "baselines/pcl_supervoxels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "datasets/frame_loader.h"
#include "tests/baselines/baseline_scenes.h"
#include "tests/support/test_data.h"

namespace sg::baselines {
namespace {

using testing::BestSegments;
using testing::MakeTwoSeparatedBoxes;

const Frame& Boxes() {
  static const Frame* const frame = new Frame(MakeTwoSeparatedBoxes());
  return *frame;
}

void ExpectInvalidPixelsUnlabeled(const Frame& f, const LabelImage& l) {
  ASSERT_EQ(l.width(), f.width);
  ASSERT_EQ(l.height(), f.height);
  for (std::size_t i = 0; i < f.size(); ++i)
    if (!f.IsValid(i)) {
      ASSERT_EQ(l[i], kUnlabeled) << "pixel " << i;
    }
}

// Two boxes apart on a table: LCCP gives the table and each box as one
// segment (a box's visible faces meet at convex edges, the table at
// concave ones), over supervoxels of about R_seed.
TEST(LccpSegmenterTest, TwoSeparatedBoxesGiveTwoObjectsAndTheTable) {
  const Frame& f = Boxes();
  SegmentationResult r;
  const Status s = LccpSegmenter().Segment(f, &r);
  ASSERT_TRUE(s.ok()) << s.ToString();
  ExpectInvalidPixelsUnlabeled(f, r.object_labels);
  ExpectInvalidPixelsUnlabeled(f, r.surfel_labels);
  const auto best = BestSegments(*f.ground_truth.object_labels, r.object_labels);
  ASSERT_EQ(best.size(), 3u);
  // Supervoxels of ~R_seed = 3 cm that straddle the box-table contact
  // cost each box a few per cent of recall (measured 0.91, 0.93).
  for (Label g : {1, 2, 3}) {
    EXPECT_GT(best.at(g).recall, 0.88) << "gt " << g;
    EXPECT_GT(best.at(g).precision, 0.95) << "gt " << g;
  }
  EXPECT_NE(best.at(2).segment, best.at(3).segment);
  EXPECT_NE(best.at(1).segment, best.at(2).segment);
  // Many supervoxels, each inside one object.
  EXPECT_GT(r.surfel_labels.CountSegments(), 50);
  EXPECT_EQ(r.objects.size(),
            static_cast<std::size_t>(r.object_labels.CountSegments()));
  std::size_t members = 0;
  for (const ObjectHypothesis& h : r.objects) members += h.surfels.size();
  EXPECT_EQ(members, static_cast<std::size_t>(r.surfel_labels.CountSegments()));
}

TEST(CpcSegmenterTest, TwoSeparatedBoxesGiveTwoObjectsAndTheTable) {
  const Frame& f = Boxes();
  SegmentationResult r;
  const Status s = CpcSegmenter().Segment(f, &r);
  ASSERT_TRUE(s.ok()) << s.ToString();
  ExpectInvalidPixelsUnlabeled(f, r.object_labels);
  const auto best = BestSegments(*f.ground_truth.object_labels, r.object_labels);
  for (Label g : {2, 3}) {
    EXPECT_GT(best.at(g).recall, 0.9) << "gt " << g;
    EXPECT_GT(best.at(g).precision, 0.9) << "gt " << g;
  }
  EXPECT_NE(best.at(2).segment, best.at(3).segment);
}

// Supervoxel size follows R_seed: a coarser seed grid gives fewer.
TEST(VccsSegmenterTest, SeedResolutionControlsTheSupervoxelCount) {
  const Frame& f = Boxes();
  VccsOptions fine, coarse;
  fine.seed_resolution_m = 0.03f;
  coarse.seed_resolution_m = 0.1f;
  SegmentationResult rf, rc;
  ASSERT_TRUE(VccsSegmenter(fine).Segment(f, &rf).ok());
  ASSERT_TRUE(VccsSegmenter(coarse).Segment(f, &rc).ok());
  ExpectInvalidPixelsUnlabeled(f, rf.surfel_labels);
  EXPECT_TRUE(rf.object_labels.empty());
  // Seed spacing ratio 3.3 in 2D: about 11x as many on the surfaces.
  EXPECT_GT(rf.surfel_labels.CountSegments(),
            4 * rc.surfel_labels.CountSegments());
  // Supervoxels hardly leak across objects: almost every pixel lies in the
  // object that holds most of its supervoxel (only small supervoxels at
  // the box-table contacts straddle).
  const LabelImage& gt = *f.ground_truth.object_labels;
  const auto majority = BestSegments(rf.surfel_labels, gt);
  std::size_t agree = 0, labelled = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (rf.surfel_labels[i] == kUnlabeled || gt[i] == kUnlabeled) continue;
    ++labelled;
    agree += majority.at(rf.surfel_labels[i]).segment == gt[i] ? 1 : 0;
  }
  EXPECT_GT(static_cast<double>(agree) / labelled, 0.98);
}

TEST(VccsSegmenterTest, RgbOnlyVariantRunsAndDiffers) {
  VccsOptions rgb;
  rgb.use_normals = false;
  SegmentationResult a, b;
  ASSERT_TRUE(VccsSegmenter(rgb).Segment(Boxes(), &a).ok());
  ASSERT_TRUE(VccsSegmenter().Segment(Boxes(), &b).ok());
  EXPECT_NE(a.surfel_labels.data(), b.surfel_labels.data());
}

TEST(LccpSegmenterTest, IsDeterministic) {
  SegmentationResult a, b;
  ASSERT_TRUE(LccpSegmenter().Segment(Boxes(), &a).ok());
  ASSERT_TRUE(LccpSegmenter().Segment(Boxes(), &b).ok());
  EXPECT_EQ(a.surfel_labels.data(), b.surfel_labels.data());
  EXPECT_EQ(a.object_labels.data(), b.object_labels.data());
}

// PCL visits LCCP's supervoxels in the order of their heap addresses (a
// boost::adjacency_list<setS, setS>), and its small-segment merge depends on
// that order: the real frame_2012... gave 29, 30 or 31 segments depending
// only on earlier allocations (the length of `process --out`). With the
// merge done in supervoxel-label order (pcl_supervoxels.cc), a run after
// the heap was riddled with holes of every small size gives the same
// labels as a run on a fresh heap.
TEST(LccpSegmenterTest, SameLabelsWhateverTheHeapLayout) {
  SG_REQUIRE_SHARED_DATA(data);
  Frame frame;
  ASSERT_TRUE(
      LoadFrame((data / "real" / "frame_20121214T142256.332395.pcd").string(),
                &frame)
          .ok());
  SegmentationResult a, b;
  ASSERT_TRUE(LccpSegmenter().Segment(frame, &a).ok());
  // Blocks of 16..272 bytes, every other one freed, in shuffled order.
  std::vector<std::unique_ptr<char[]>> blocks(20000);
  std::mt19937 rng(7);
  for (std::size_t k = 0; k < blocks.size(); ++k)
    blocks[k] = std::make_unique<char[]>(16 + 16 * (rng() % 17));
  std::shuffle(blocks.begin(), blocks.end(), rng);
  for (std::size_t k = 0; k < blocks.size(); k += 2) blocks[k].reset();
  ASSERT_TRUE(LccpSegmenter().Segment(frame, &b).ok());
  EXPECT_EQ(a.objects.size(), b.objects.size());
  EXPECT_EQ(a.object_labels.data(), b.object_labels.data());
}

TEST(CpcSegmenterTest, IsDeterministic) {
  SegmentationResult a, b;
  ASSERT_TRUE(CpcSegmenter().Segment(Boxes(), &a).ok());
  ASSERT_TRUE(CpcSegmenter().Segment(Boxes(), &b).ok());
  EXPECT_EQ(a.object_labels.data(), b.object_labels.data());
}

TEST(PclSupervoxelsTest, EmptyAndAllInvalidFramesFailCleanly) {
  SegmentationResult r;
  for (Segmenter* s : std::initializer_list<Segmenter*>{
           new VccsSegmenter(), new LccpSegmenter(), new CpcSegmenter()}) {
    std::unique_ptr<Segmenter> owned(s);
    EXPECT_EQ(s->Segment(Frame{}, &r).code(), StatusCode::kInvalidArgument)
        << s->name();
    EXPECT_EQ(s->Segment(Frame::Allocate("nan", 8, 6), &r).code(),
              StatusCode::kFailedPrecondition)
        << s->name();
  }
}

TEST(PclSupervoxelsTest, InvalidOptionsFailBeforeAnyWork) {
  LccpOptions o;
  o.concavity_tolerance_deg = 200.0f;
  SegmentationResult r;
  const Status s = LccpSegmenter(o).Segment(Boxes(), &r);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("concavity_tolerance_deg"), std::string::npos);
}

}  // namespace
}  // namespace sg::baselines
