#include "algorithms/grouping/container_rim.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "algorithms/grouping/object_grouping.h"
#include "datasets/synthetic/objects.h"
#include "datasets/synthetic/test_scenes.h"

namespace sg {
namespace {

// Surfels = the generator's surface patches (exact segmentation), so every
// merge or cut below is the grouping's; the container's rim (the top cap of
// its primitive `rim_primitive` of object 0, 2-3 px wide here) is part of
// its outer wall, as on osd-learn, where the rim is never a surfel of its
// own (-1: no container).
SegmentationResult PatchSurfels(const synth::Scene& scene, const Frame& frame,
                                int rim_primitive) {
  SegmentationResult seg;
  const LabelImage& patches = *frame.ground_truth.patch_labels;
  const Label rim = rim_primitive < 0
                        ? kUnlabeled
                        : synth::PatchLabel(scene, 0, rim_primitive, 2);
  const Label outer = rim_primitive < 0
                          ? kUnlabeled
                          : synth::PatchLabel(scene, 0, rim_primitive, 0);
  seg.surfel_labels = LabelImage(frame.width, frame.height);
  for (std::size_t i = 0; i < patches.data().size(); ++i) {
    if (!Frame::IsValidPoint(frame.points[i])) continue;
    const Label p = patches.data()[i];
    seg.surfel_labels.data()[i] = p == rim && rim != kUnlabeled ? outer : p;
  }
  // Mean normals from the exact surface normals, as the surfel stage's come
  // from the point normals (a curved wall's plane normal is its chord's).
  EXPECT_TRUE(ComputeSurfelStats(frame, seg.surfel_labels,
                                 &frame.ground_truth.normals, &seg.surfels)
                  .ok());
  return seg;
}

SegmentationResult Group(const synth::Scene& scene, const Frame& frame,
                         int rim_primitive, bool containers) {
  SegmentationResult seg = PatchSurfels(scene, frame, rim_primitive);
  GroupingOptions o;
  o.container.enabled = containers;
  const Status st = GroupSurfels(frame, o, &seg);
  EXPECT_TRUE(st.ok()) << st.ToString();
  return seg;
}

// Hypotheses over the pixels of ground-truth object `object`, counting only
// hypotheses that hold at least 2 % of it.
int HypothesesOn(const Frame& frame, const SegmentationResult& seg,
                 Label object) {
  const LabelImage& gt = *frame.ground_truth.object_labels;
  std::map<Label, int> count;
  int total = 0;
  for (std::size_t i = 0; i < gt.data().size(); ++i) {
    if (gt.data()[i] != object || seg.object_labels.data()[i] == 0) continue;
    ++count[seg.object_labels.data()[i]];
    ++total;
  }
  int n = 0;
  for (const auto& [label, c] : count) n += c >= 0.02 * total;
  return n;
}

// Every hypothesis holds pixels of one ground-truth object only.
void ExpectPure(const Frame& frame, const SegmentationResult& seg) {
  const LabelImage& gt = *frame.ground_truth.object_labels;
  std::map<Label, std::set<Label>> objects_of;
  for (std::size_t i = 0; i < gt.data().size(); ++i) {
    const Label h = seg.object_labels.data()[i];
    if (h != 0 && gt.data()[i] != 0) objects_of[h].insert(gt.data()[i]);
  }
  for (const auto& [h, objects] : objects_of)
    EXPECT_EQ(objects.size(), 1u) << "hypothesis " << h << ": " << seg.message;
}

// The Kinect sensor model (noise, quantisation, dropped grazing pixels);
// one render per test keeps each well under 0.5 s.
synth::TestSceneOptions Options() {
  synth::TestSceneOptions o;
  o.sensor_model = synth::SensorModelOptions();
  o.seed = 5;
  return o;
}

// A container (object 0) on the table with, when `box_behind`, a box
// 8 x 16 x 5 cm behind it (lower than the rim: seen over it, inside the
// container's image outline but outside its rim circle).
synth::Scene ContainerScene(const synth::SceneObject& container,
                            bool box_behind) {
  synth::Scene scene = synth::CylinderOnTableScene(Options());
  scene.objects = {container};
  if (box_behind) {
    synth::SceneObject box = synth::MakeBoxObject(
        {0.08, 0.16, 0.05}, synth::Material{{0.8, 0.2, 0.2}});
    box.pose =
        Eigen::Translation3d(0.15, 0.0, 0.0) * Eigen::Isometry3d::Identity();
    scene.objects.push_back(box);
  }
  return scene;
}

// Seen from 50 deg above at 1 m, the outer wall hides the inside at the
// near rim (centimetres behind it), so the paper's grouping keeps inside
// and outside apart; the rim the outer wall traces joins them.
void ExpectInsideJoinsOnlyWithRims(const synth::Scene& scene,
                                   int rim_primitive) {
  const Frame frame = synth::RenderTestScene(scene, Options());
  const Label container = synth::ObjectLabel(0);
  const SegmentationResult paper = Group(scene, frame, rim_primitive, false);
  EXPECT_GE(HypothesesOn(frame, paper, container), 2) << paper.message;
  const SegmentationResult rims = Group(scene, frame, rim_primitive, true);
  EXPECT_EQ(HypothesesOn(frame, rims, container), 1) << rims.message;
  ExpectPure(frame, rims);
}

// A mug (synth::MakeMug, r 4 cm, h 15 cm; its tube is primitive 1).
TEST(ContainerRimTest, MugInsideJoinsItsOuterWallOnlyWithRims) {
  ExpectInsideJoinsOnlyWithRims(
      ContainerScene(synth::MakeMug(0.04, 0.15, synth::Material()), false), 1);
}

// A bowl (synth::MakeBowl, r 8 cm, primitive 0) and a box behind it that
// must stay apart. The rule needs the support plane: the bowl's outer wall
// curves away under it and never touches the table, so the box is also
// the object that makes the table the support.
TEST(ContainerRimTest, BowlInsideJoinsItsOuterWallNotTheBoxBehind) {
  ExpectInsideJoinsOnlyWithRims(
      ContainerScene(synth::MakeBowl(0.08, synth::Material()), true), 0);
}

// Objects that are not containers, or stand on one, gain no merge: the
// paper's hypotheses exactly (the touching boxes' front faces are
// co-planar, so the paper's test itself joins them; the rule adds nothing).
void ExpectNoMerge(const synth::Scene& scene) {
  const Frame frame = synth::RenderTestScene(scene, Options());
  const SegmentationResult paper = Group(scene, frame, -1, false);
  const SegmentationResult rims = Group(scene, frame, -1, true);
  EXPECT_EQ(rims.object_labels.data(), paper.object_labels.data())
      << rims.message;
  EXPECT_NE(rims.message.find("0 container rims"), std::string::npos)
      << rims.message;
}

TEST(ContainerRimTest, TouchingBoxesGainNoMerge) {
  ExpectNoMerge(synth::TouchingBoxesScene(Options()));
}

TEST(ContainerRimTest, BoxOnCylinderGainsNoMerge) {
  ExpectNoMerge(synth::BoxOnCylinderScene(Options()));
}

TEST(ContainerRimTest, OptionValidation) {
  std::string why;
  EXPECT_TRUE(ContainerOptions().IsValid(&why));
  ContainerOptions o;
  o.max_radius_m = 0.01f;  // below min_radius_m
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("radius"), std::string::npos);
  o = ContainerOptions();
  o.min_inside_fraction = 1.5f;
  EXPECT_FALSE(o.IsValid(&why));
  o = ContainerOptions();
  o.window_radius_px = 0;
  EXPECT_FALSE(o.IsValid(&why));
  GroupingOptions g;
  g.container.min_rim_pixels = 1;
  EXPECT_FALSE(g.IsValid(&why));
}

}  // namespace
}  // namespace sg
