#include "baselines/tabletop.h"

#include <gtest/gtest.h>

#include "tests/baselines/baseline_scenes.h"

namespace sg::baselines {
namespace {

using testing::BestSegments;
using testing::MakeTwoSeparatedBoxes;

const Frame& TabletopBoxes() {
  static const Frame* const frame = new Frame(MakeTwoSeparatedBoxes());
  return *frame;
}

void ExpectTwoBoxesAndSupport(const SegmentationResult& r) {
  const Frame& f = TabletopBoxes();
  for (std::size_t i = 0; i < f.size(); ++i)
    if (!f.IsValid(i)) {
      ASSERT_EQ(r.object_labels[i], kUnlabeled);
    }
  const auto best = BestSegments(*f.ground_truth.object_labels, r.object_labels);
  ASSERT_EQ(best.size(), 3u);
  EXPECT_EQ(best.at(1).segment, 1);  // the support plane is label 1
  // Organized planes leave out the high-curvature band around the boxes
  // (measured 0.84); RANSAC takes every point within 1 cm.
  EXPECT_GT(best.at(1).recall, 0.8);
  for (Label g : {2, 3}) {
    // The bottom 1 cm of each box stays below min_height_m.
    EXPECT_GT(best.at(g).recall, 0.9) << "gt " << g;
    EXPECT_GT(best.at(g).precision, 0.99) << "gt " << g;
  }
  EXPECT_NE(best.at(2).segment, best.at(3).segment);
  ASSERT_EQ(r.objects.size(), 3u);
  EXPECT_TRUE(r.objects[0].is_support);
  EXPECT_FALSE(r.objects[1].is_support);
  EXPECT_FALSE(r.objects[2].is_support);
  EXPECT_EQ(r.surfel_labels.data(), r.object_labels.data());
}

TEST(TabletopSegmenterTest, OrganizedPlaneGivesTwoBoxesAndTheSupport) {
  SegmentationResult r;
  const Status s = TabletopSegmenter().Segment(TabletopBoxes(), &r);
  ASSERT_TRUE(s.ok()) << s.ToString();
  ExpectTwoBoxesAndSupport(r);
}

TEST(TabletopSegmenterTest, RansacPlaneGivesTwoBoxesAndTheSupport) {
  TabletopOptions o;
  o.plane_method = TabletopPlaneMethod::kRansac;
  SegmentationResult r;
  const Status s = TabletopSegmenter(o).Segment(TabletopBoxes(), &r);
  ASSERT_TRUE(s.ok()) << s.ToString();
  ExpectTwoBoxesAndSupport(r);
}

TEST(TabletopSegmenterTest, IsDeterministic) {
  for (auto method :
       {TabletopPlaneMethod::kOrganized, TabletopPlaneMethod::kRansac}) {
    TabletopOptions o;
    o.plane_method = method;
    SegmentationResult a, b;
    ASSERT_TRUE(TabletopSegmenter(o).Segment(TabletopBoxes(), &a).ok());
    ASSERT_TRUE(TabletopSegmenter(o).Segment(TabletopBoxes(), &b).ok());
    EXPECT_EQ(a.object_labels.data(), b.object_labels.data());
  }
}

TEST(TabletopSegmenterTest, FailsCleanly) {
  SegmentationResult r;
  EXPECT_EQ(TabletopSegmenter().Segment(Frame{}, &r).code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(TabletopSegmenter().Segment(Frame::Allocate("nan", 8, 6), &r)
                .code(),
            StatusCode::kFailedPrecondition);
  // A few valid points: no plane of min_plane_inliers.
  Frame tiny = Frame::Allocate("tiny", 8, 6);
  for (int i = 0; i < 10; ++i) tiny.points[i] = Eigen::Vector3f(0.01f * i, 0, 1);
  Status s = TabletopSegmenter().Segment(tiny, &r);
  EXPECT_EQ(s.code(), StatusCode::kFailedPrecondition) << s.ToString();
  // A frame smaller than the normal window, enough points for a plane.
  TabletopOptions few;
  few.min_plane_inliers = 10;
  s = TabletopSegmenter(few).Segment(tiny, &r);
  EXPECT_EQ(s.code(), StatusCode::kFailedPrecondition) << s.ToString();
  EXPECT_NE(s.message().find("too small"), std::string::npos);
  TabletopOptions bad;
  bad.max_height_m = 0.0f;
  EXPECT_EQ(TabletopSegmenter(bad).Segment(TabletopBoxes(), &r).code(),
            StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace sg::baselines
