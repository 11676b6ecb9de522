#include "algorithms/grasping/support_protrusions.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "algorithms/grouping/surfel_stats.h"
#include "algorithms/normals/organized_normals.h"
#include "algorithms/surfels/point_features.h"
#include "datasets/synthetic/objects.h"
#include "datasets/synthetic/test_scenes.h"

namespace sg {
namespace {

// A box left inside the table's surfel: the whole frame is one surfel of
// one support hypothesis.
SegmentationResult OneSupportSurfel(const Frame& frame,
                                    bool is_support = true) {
  SegmentationResult seg;
  seg.surfel_labels = LabelImage(frame.width, frame.height);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (frame.IsValid(i)) seg.surfel_labels.data()[i] = 1;
  }
  EXPECT_TRUE(
      ComputeSurfelStats(frame, seg.surfel_labels, nullptr, &seg.surfels).ok());
  ObjectHypothesis h;
  h.label = 1;
  h.surfels = {1};
  h.is_support = is_support;
  h.pixel_count = seg.surfels.front().pixels.size();
  seg.objects = {h};
  return seg;
}

// The number of regions SplitSupportProtrusions splits off (-1 when it
// fails, which fails the test).
int RegionsSplitOff(const Frame& frame, const SegmentationResult& seg,
                    const GraspOptions& o, SegmentationResult* out) {
  int count = -1;
  const Status s = SplitSupportProtrusions(frame, seg, o, out, &count);
  EXPECT_TRUE(s.ok()) << s.ToString();
  return s.ok() ? count : -1;
}

TEST(SupportProtrusionsTest, OffIsACopy) {
  const Frame frame = synth::MakeBoxOnTable(synth::BoxView::kFaceOn);
  const SegmentationResult seg = OneSupportSurfel(frame);
  SegmentationResult out;
  EXPECT_EQ(RegionsSplitOff(frame, seg, GraspOptions(), &out), 0);
  EXPECT_EQ(out.surfel_labels.data(), seg.surfel_labels.data());
  EXPECT_EQ(out.objects.size(), 1u);
}

TEST(SupportProtrusionsTest, SplitsTheBoxOffTheTablesSurfel) {
  // Box 20 x 16 x 12 cm on the table: the box's surfaces rise above the
  // table's plane (fitted to table and box together, so the box top is
  // well above it) and become one region of their own.
  const Frame frame = synth::MakeBoxOnTable(synth::BoxView::kFaceOn);
  const SegmentationResult seg = OneSupportSurfel(frame);
  GraspOptions o;
  o.support_protrusion_m = 0.01f;
  SegmentationResult out;
  int count = 0;
  ASSERT_TRUE(SplitSupportProtrusions(frame, seg, o, &out, &count).ok());
  ASSERT_GE(count, 1);
  ASSERT_EQ(out.objects.size(), 1u + count);
  const ObjectHypothesis& box = out.objects[1];
  EXPECT_FALSE(box.is_support);
  EXPECT_EQ(box.label, 1);  // the support's label is kept
  ASSERT_EQ(box.surfels.size(), 1u);
  const Label id = box.surfels.front();
  EXPECT_EQ(id, 2);
  // Most of the region is the ground-truth box (object 2).
  const LabelImage& gt = *frame.ground_truth.object_labels;
  std::size_t on_box = 0, region = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (out.surfel_labels.data()[i] != id) continue;
    ++region;
    on_box += gt.data()[i] == 2;
  }
  EXPECT_EQ(region, box.pixel_count);
  EXPECT_GT(static_cast<double>(on_box) / region, 0.95);
  // The input is untouched.
  EXPECT_EQ(seg.surfel_labels.MaxLabel(), 1);
}

TEST(SupportProtrusionsTest, LargeSurfelOfANonSupportObject) {
  // Grouping did not mark the table as support: table and box are one
  // surfel of an ordinary hypothesis. Only protrusion_min_extent_m makes the
  // split look at it.
  const Frame frame = synth::MakeBoxOnTable(synth::BoxView::kFaceOn);
  const SegmentationResult seg = OneSupportSurfel(frame, /*is_support=*/false);
  GraspOptions o;
  o.support_protrusion_m = 0.01f;
  SegmentationResult out;
  int count = -1;
  EXPECT_EQ(RegionsSplitOff(frame, seg, o, &out), 0);
  const float extent = SurfelMinorExtentM(frame, seg.surfels.front());
  EXPECT_GT(extent, 0.17f);  // the table, far wider than the gripper
  o.protrusion_min_extent_m = extent + 0.01f;  // just too wide: not split
  EXPECT_EQ(RegionsSplitOff(frame, seg, o, &out), 0);
  o.protrusion_min_extent_m = 0.17f;  // 2 x the 8.5 cm opening
  ASSERT_TRUE(SplitSupportProtrusions(frame, seg, o, &out, &count).ok());
  ASSERT_GE(count, 1);
  ASSERT_EQ(out.objects.size(), 1u + count);
  EXPECT_FALSE(out.objects[1].is_support);
  EXPECT_EQ(out.objects[1].label, 1);  // the owner's label is kept
  const LabelImage& gt = *frame.ground_truth.object_labels;
  const Label id = out.objects[1].surfels.front();
  std::size_t on_box = 0, region = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (out.surfel_labels.data()[i] != id) continue;
    ++region;
    on_box += gt.data()[i] == 2;
  }
  EXPECT_GT(static_cast<double>(on_box) / region, 0.95);
}

// Fraction of the pixels of surfel `id` in `seg` whose ground-truth object is
// `object`, and their count.
double FractionOnObject(const Frame& frame, const SegmentationResult& seg,
                        Label id, Label object, std::size_t* region) {
  const LabelImage& gt = *frame.ground_truth.object_labels;
  std::size_t on = 0;
  *region = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (seg.surfel_labels.data()[i] != id) continue;
    ++*region;
    on += gt.data()[i] == object;
  }
  return *region == 0 ? 0.0 : static_cast<double>(on) / *region;
}

// The test scene at ~0.9 m under the Kinect sensor model (axial noise,
// quantisation, dropouts), seed 7.
synth::TestSceneOptions KinectAt90cm() {
  synth::TestSceneOptions to;
  to.camera_distance_m = 0.9;
  to.sensor_model = synth::SensorModelOptions();
  to.seed = 7;
  return to;
}

// The face-on box-on-table scene with its box replaced by a flat box of
// `size_m` (x, y, thickness) and `material`, in the same pose.
synth::Scene PlateOnTable(const Eigen::Vector3d& size_m,
                          const synth::Material& material,
                          const synth::TestSceneOptions& to) {
  synth::Scene scene = synth::BoxOnTableScene(synth::BoxView::kFaceOn, to);
  const Eigen::Isometry3d pose = scene.objects[0].pose;
  scene.objects[0] = synth::MakeBoxObject(size_m, material);
  scene.objects[0].pose = pose;
  return scene;
}

// A 10 x 6 cm dark blue card 1 mm thick on the grey table (PlateOnTable).
synth::Scene BlueCardOnTable(const synth::TestSceneOptions& to) {
  synth::Material blue;
  blue.albedo = {0.1, 0.15, 0.5};
  return PlateOnTable({0.10, 0.06, 0.001}, blue, to);
}

TEST(SupportProtrusionsTest, FlatObjectAboveTheSensorNoise) {
  // A 10 x 6 cm plate 6 mm thick on the table at ~0.9 m with the Kinect
  // sensor model (axial noise 1.425e-3 z^2 = 1.2 mm, quantisation,
  // dropouts): below the fixed 10 mm threshold, above 4 sigma(z) = 4.6 mm;
  // the table's noise alone gives no region.
  const synth::TestSceneOptions to = KinectAt90cm();
  synth::Scene scene = PlateOnTable({0.10, 0.06, 0.006}, {}, to);
  const Frame frame = synth::RenderTestScene(scene, to);
  const SegmentationResult seg = OneSupportSurfel(frame);
  GraspOptions o;
  o.support_protrusion_m = 0.01f;
  SegmentationResult out;
  EXPECT_EQ(RegionsSplitOff(frame, seg, o, &out), 0);
  o.protrusion_noise_sigmas = 4.0f;
  ASSERT_EQ(RegionsSplitOff(frame, seg, o, &out), 1);
  std::size_t region = 0;
  EXPECT_GT(FractionOnObject(frame, out, 2, 2, &region), 0.95);
  EXPECT_GT(region, 1000u);  // most of the plate's ~3000 pixels
  // The table alone (the plate removed): no region at 4 sigma.
  scene.objects.clear();
  const Frame table = synth::RenderTestScene(scene, to);
  EXPECT_EQ(RegionsSplitOff(table, OneSupportSurfel(table), o, &out), 0);
}

TEST(SupportProtrusionsTest, ThinObjectOfAnotherColour) {
  // A 10 x 6 cm dark blue card 1 mm thick on the grey table at ~0.9 m with
  // the Kinect sensor model: far below 4 sigma(z) = 4.6 mm, so the height
  // test alone finds nothing; its Lab distance from the table's median
  // colour (Eq. 2's D_c) finds it; the table alone gives no region.
  const synth::TestSceneOptions to = KinectAt90cm();
  synth::Scene scene = BlueCardOnTable(to);
  const Frame frame = synth::RenderTestScene(scene, to);
  const SegmentationResult seg = OneSupportSurfel(frame);
  GraspOptions o;
  o.support_protrusion_m = 0.01f;
  o.protrusion_noise_sigmas = 4.0f;
  SegmentationResult out;
  EXPECT_EQ(RegionsSplitOff(frame, seg, o, &out), 0);
  o.protrusion_colour_lab = 20.0f;
  o.protrusion_colour_min_height_m = -1.0f;  // colour alone
  ASSERT_EQ(RegionsSplitOff(frame, seg, o, &out), 1);
  std::size_t region = 0;
  EXPECT_GT(FractionOnObject(frame, out, 2, 2, &region), 0.95);
  const LabelImage& gt = *frame.ground_truth.object_labels;
  const std::size_t card =
      std::count(gt.data().begin(), gt.data().end(), Label{2});
  EXPECT_GT(region, card * 9 / 10);  // nearly all of the card's pixels
  scene.objects.clear();
  const Frame table = synth::RenderTestScene(scene, to);
  EXPECT_EQ(RegionsSplitOff(table, OneSupportSurfel(table), o, &out), 0);
}

// The colour test with the surfel stage's point features splits the card
// off exactly as the conversion of every candidate's colour does, also when
// a third of the pixels lack valid features (their colour is converted);
// and it does read the features: with every pixel's Lab overwritten by the
// table's mean colour, the card is no longer found.
TEST(SupportProtrusionsTest, ColourTestReadsTheSurfelStagesLab) {
  const synth::TestSceneOptions to = KinectAt90cm();
  const Frame frame = synth::RenderTestScene(BlueCardOnTable(to), to);
  const SegmentationResult seg = OneSupportSurfel(frame);
  NormalImage normals;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, {}, &normals).ok());
  PointFeatures features;
  ASSERT_TRUE(ComputePointFeatures(frame, normals, 5, &features).ok());
  GraspOptions o;
  o.support_protrusion_m = 0.01f;
  o.protrusion_noise_sigmas = 4.0f;
  o.protrusion_colour_lab = 20.0f;
  o.protrusion_colour_min_height_m = -1.0f;
  SegmentationResult converted, read;
  int n_converted = -1, n_read = -1;
  ASSERT_TRUE(
      SplitSupportProtrusions(frame, seg, o, &converted, &n_converted).ok());
  ASSERT_EQ(n_converted, 1);
  PointFeatures partial = features;
  for (std::size_t i = 0; i < frame.size(); i += 3) {
    partial.valid[i] = 0;
    partial.lab[i] = Eigen::Vector3f::Constant(NAN);
  }
  for (const PointFeatures* f : {&features, &partial}) {
    ASSERT_TRUE(SplitSupportProtrusions(frame, seg, o, &read, &n_read, f).ok());
    EXPECT_EQ(n_read, n_converted);
    EXPECT_EQ(read.surfel_labels.data(), converted.surfel_labels.data());
  }
  const Eigen::Vector3f table = seg.surfels.front().mean_lab;
  for (std::size_t i = 0; i < frame.size(); ++i) features.lab[i] = table;
  ASSERT_TRUE(
      SplitSupportProtrusions(frame, seg, o, &read, &n_read, &features).ok());
  EXPECT_EQ(n_read, 0);
}

TEST(SupportProtrusionsTest, UnlabelledObjectInsideTheTablesSurfel) {
  // The surfel stage labelled the table (surfel 1) but left the box's
  // pixels unlabelled (0): a hole of the table's surfel. Only
  // protrusion_include_unlabelled finds it.
  const Frame frame = synth::MakeBoxOnTable(synth::BoxView::kFaceOn);
  SegmentationResult seg = OneSupportSurfel(frame);
  const LabelImage& gt = *frame.ground_truth.object_labels;
  std::size_t box_pixels = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (gt.data()[i] == 2) {
      seg.surfel_labels.data()[i] = 0;
      box_pixels += frame.IsValid(i);
    }
  }
  ASSERT_TRUE(
      ComputeSurfelStats(frame, seg.surfel_labels, nullptr, &seg.surfels).ok());
  seg.objects.front().pixel_count = seg.surfels.front().pixels.size();
  GraspOptions o;
  o.support_protrusion_m = 0.01f;
  SegmentationResult out;
  EXPECT_EQ(RegionsSplitOff(frame, seg, o, &out), 0);
  o.protrusion_include_unlabelled = true;
  ASSERT_EQ(RegionsSplitOff(frame, seg, o, &out), 1);
  std::size_t region = 0;
  EXPECT_DOUBLE_EQ(FractionOnObject(frame, out, 2, 2, &region), 1.0);
  EXPECT_GT(region, box_pixels * 9 / 10);
  EXPECT_EQ(out.objects[1].pixel_count, region);
}

TEST(SupportProtrusionsTest, MinorExtentOfAStrip) {
  // Known answer: a flat 30 x 6 cm strip of points, uniformly sampled on a
  // 1 mm grid, has minor extent 6 cm (sqrt(12 var) of a uniform width).
  Frame frame;
  frame.width = 300;
  frame.height = 60;
  frame.points.assign(frame.width * frame.height, Eigen::Vector3f::Zero());
  frame.colors.assign(frame.points.size(), Rgb8{});
  Surfel s;
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * frame.width + u;
      frame.points[i] = Eigen::Vector3f(1e-3f * u, 1e-3f * v, 0.8f);
      s.pixels.push_back(static_cast<std::uint32_t>(i));
    }
  }
  EXPECT_NEAR(SurfelMinorExtentM(frame, s), 0.06f, 0.002f);
}

TEST(SupportProtrusionsTest, SizeMismatchFails) {
  const Frame frame = synth::MakeBoxOnTable(synth::BoxView::kFaceOn);
  SegmentationResult seg = OneSupportSurfel(frame);
  seg.surfel_labels = LabelImage(4, 4);
  GraspOptions o;
  o.support_protrusion_m = 0.01f;
  SegmentationResult out;
  EXPECT_FALSE(SplitSupportProtrusions(frame, seg, o, &out).ok());
}

}  // namespace
}  // namespace sg
