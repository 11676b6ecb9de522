#include "baselines/quickshift_segmenter.h"

#include <gtest/gtest.h>

#include "tests/baselines/superpixel_test_util.h"

namespace sg::baselines {
namespace {

using testing::SegmentsStraddling;
using testing::TwoColourFrame;

// Known answer: on a red | blue image (Lab distance ~ 100, far above
// ratio * distance < max_dist) no quick-shift tree links across the edge,
// and cutting the forest to 40 trees keeps that true.
TEST(QuickshiftSegmenterTest, TwoColourImageSplitsAlongTheEdge) {
  QuickshiftOptions o;
  o.kernel_size = 3.0;
  o.max_dist = 20.0;
  const Frame f = TwoColourFrame(165, testing::HalfResolution());
  SegmentationResult r;
  Status s = QuickshiftSegmenter(o).Segment(f, &r);
  ASSERT_TRUE(s.ok()) << s.ToString();
  EXPECT_EQ(SegmentsStraddling(r.surfel_labels, 165), 0) << r.message;
  const int forest_trees = r.surfel_labels.CountSegments();
  EXPECT_GE(forest_trees, 2);

  o.num_segments = forest_trees + 40;
  SegmentationResult cut;
  s = QuickshiftSegmenter(o).Segment(f, &cut);
  ASSERT_TRUE(s.ok()) << s.ToString();
  EXPECT_EQ(SegmentsStraddling(cut.surfel_labels, 165), 0);
  EXPECT_GT(cut.surfel_labels.CountSegments(), forest_trees) << cut.message;
  EXPECT_LE(cut.surfel_labels.CountSegments(), forest_trees + 40) << cut.message;
}

TEST(QuickshiftSegmenterTest, GeometryChannelsSeparateAUniformlyColouredBox) {
  const Frame f = testing::UniformGreyBoxFrame(testing::HalfResolution());
  const LabelImage& gt = *f.ground_truth.object_labels;
  QuickshiftOptions o;
  o.kernel_size = 3.0;
  o.max_dist = 20.0;
  o.features.channels = FeatureChannels::kLabDepthNormals;
  SegmentationResult r;
  const Status s = QuickshiftSegmenter(o).Segment(f, &r);
  ASSERT_TRUE(s.ok()) << s.ToString();
  EXPECT_NE(testing::MajorityLabel(gt, r.surfel_labels, 1),
            testing::MajorityLabel(gt, r.surfel_labels, 2))
      << r.message;
}

TEST(QuickshiftSegmenterTest, InvalidOptionsFail) {
  QuickshiftOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.max_dist = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("max_dist"), std::string::npos);
  o = QuickshiftOptions{};
  o.num_segments = -1;
  SegmentationResult r;
  EXPECT_EQ(QuickshiftSegmenter(o).Segment(TwoColourFrame(), &r).code(),
            StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace sg::baselines
