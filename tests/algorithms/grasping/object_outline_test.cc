#include "algorithms/grasping/object_outline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "algorithms/grasping/grasp_selection.h"
#include "algorithms/grouping/surfel_stats.h"
#include "tests/algorithms/grasping/grasp_test_scenes.h"

namespace sg {
namespace {

using testing::BoxOnTable;
using testing::RenderTestScene;
using testing::TestScene;
using testing::TestSceneSpec;

// A 4 x 12 cm box (6 cm tall) seen from straight above, its top face cut
// across its length into four 4 x 3 cm surfels of the one object 2, as the
// surfel stage fragments a flat real object.
TestScene FragmentedBox() {
  TestSceneSpec spec;
  spec.boxes.push_back(BoxOnTable(spec, 0.02f, -0.01f, 0.04f, 0.12f, 0.06f, 2));
  TestScene scene = RenderTestScene(spec);
  const LabelImage& objects = scene.seg.object_labels;
  const Label first =
      static_cast<Label>(scene.seg.surfel_labels.MaxLabel() + 1);
  for (std::size_t i = 0; i < scene.frame.size(); ++i) {
    if (objects.data()[i] != 2 || !scene.frame.IsValid(i)) continue;
    const float y = scene.frame.points[i].y();  // -0.07 .. 0.05
    const int band = std::clamp(static_cast<int>((y + 0.07f) / 0.03f), 0, 3);
    scene.seg.surfel_labels.data()[i] = static_cast<Label>(first + band);
  }
  EXPECT_TRUE(ComputeSurfelStats(scene.frame, scene.seg.surfel_labels, nullptr,
                                 &scene.seg.surfels)
                  .ok());
  for (ObjectHypothesis& o : scene.seg.objects) {
    if (o.label == 2)
      o.surfels = {first, Label(first + 1), Label(first + 2), Label(first + 3)};
  }
  return scene;
}

TEST(ObjectOutlineTest, MergesTheObjectsSurfelsIntoOne) {
  TestScene scene = FragmentedBox();
  std::vector<ObjectHypothesis> objects = scene.seg.objects;
  std::size_t member_pixels = 0;
  for (const Surfel& s : scene.seg.surfels) {
    if (s.id != 1) member_pixels += s.pixels.size();
  }
  const std::size_t before = scene.seg.surfels.size();
  ASSERT_TRUE(MergeObjectSurfels(scene.frame, &objects, &scene.seg).ok());
  ASSERT_EQ(scene.seg.surfels.size(), before + 1);
  const Surfel& u = scene.seg.surfels.back();
  for (const ObjectHypothesis& o : objects) {
    if (o.label == 2) {
      EXPECT_EQ(o.surfels, std::vector<Label>{u.id});
    } else {
      EXPECT_EQ(o.surfels.size(), 1u);  // the table: as it was
    }
  }
  EXPECT_EQ(u.pixels.size(), member_pixels);
  for (std::uint32_t i : u.pixels) EXPECT_EQ(scene.seg.surfel_labels[i], u.id);
  EXPECT_NEAR(u.mean_normal.z(), -1.0f, 1e-4f);  // the top, facing the camera
  EXPECT_NEAR(u.centroid_m.y(), -0.01f, 1e-3f);  // the face's centre
}

// Whether pixel i of `labels` has all four 4-neighbours inside the image
// and labelled l (written out here, independently of IsSurfelBoundaryPixel).
bool Interior(const LabelImage& labels, std::uint32_t i, Label l) {
  const int w = labels.width(), h = labels.height();
  const int u = static_cast<int>(i) % w, v = static_cast<int>(i) / w;
  if (u == 0 || v == 0 || u == w - 1 || v == h - 1) return false;
  return labels.at(u - 1, v) == l && labels.at(u + 1, v) == l &&
         labels.at(u, v - 1) == l && labels.at(u, v + 1) == l;
}

// The union's boundary is its own outline: the members' boundary pixels
// along the three cuts between them are interior to the union.
TEST(ObjectOutlineTest, UnionBoundaryHoldsNoPixelOfTheCuts) {
  TestScene scene = FragmentedBox();
  std::vector<ObjectHypothesis> objects = scene.seg.objects;
  std::vector<std::uint32_t> members_boundary;
  for (const Surfel& s : scene.seg.surfels) {
    if (s.id != 1)
      members_boundary.insert(members_boundary.end(), s.boundary.begin(),
                              s.boundary.end());
  }
  ASSERT_TRUE(MergeObjectSurfels(scene.frame, &objects, &scene.seg).ok());
  const Surfel& u = scene.seg.surfels.back();
  const LabelImage& labels = scene.seg.surfel_labels;
  // The members' lists hold the cuts (two rows of pixels per cut, across
  // the 4 cm face): the old union boundary, their concatenation.
  std::size_t on_cuts = 0;
  for (std::uint32_t i : members_boundary) on_cuts += Interior(labels, i, u.id);
  EXPECT_GT(on_cuts, 3u * 2u * 20u);
  std::vector<std::uint32_t> expected;
  for (std::uint32_t i : u.pixels) {
    if (!Interior(labels, i, u.id)) expected.push_back(i);
  }
  EXPECT_EQ(u.boundary, expected);
  EXPECT_LE(u.boundary.size() + on_cuts, members_boundary.size());
  // No boundary point lies at a cut's height: the face's rows
  // y = -0.04, -0.01, 0.02 m are crossed only at the box's two long sides.
  for (std::uint32_t i : u.boundary) {
    const Eigen::Vector3f& p = scene.frame.points[i];
    if (!scene.frame.IsValid(i) || std::abs(p.x() - 0.02f) > 0.015f) continue;
    for (float cut : {-0.04f, -0.01f, 0.02f})
      EXPECT_GT(std::abs(p.y() - cut), 0.003f) << "pixel " << i;
  }
}

TEST(ObjectOutlineTest, FragmentedBoxIsGraspedAtItsCentreOnlyWithTheOption) {
  const TestScene scene = FragmentedBox();
  GraspOptions o;  // the paper's values
  std::vector<Grasp> grasps;
  GraspSelectionStats stats;
  // Per surfel (the paper): a fragment's chord, through the fragment's mean.
  ASSERT_TRUE(SelectGrasps(scene.frame, scene.seg, o, &grasps, &stats).ok());
  ASSERT_EQ(grasps.size(), 1u) << stats.message;
  EXPECT_GT(std::abs(0.5f * (grasps[0].p_g.y() + grasps[0].q_g.y()) + 0.01f),
            0.01f);
  // On the object's outline: across the 4 cm at the top face's centre.
  o.grasp_object_outline = true;
  ASSERT_TRUE(SelectGrasps(scene.frame, scene.seg, o, &grasps, &stats).ok());
  ASSERT_EQ(grasps.size(), 1u) << stats.message;
  const Grasp& g = grasps[0];
  EXPECT_EQ(g.object, 2);
  EXPECT_NEAR(g.width_m, 0.04f, 0.005f);
  EXPECT_NEAR(std::abs(g.L_r.col(0).x()), 1.0f, 1e-3f);
  EXPECT_NEAR(0.5f * (g.p_g.y() + g.q_g.y()), -0.01f, 0.003f);
  EXPECT_NEAR(g.p_g.z(), 0.74f, 1e-3f);
}

TEST(ObjectOutlineTest, SingleSurfelObjectsAreUnchanged) {
  TestSceneSpec spec;
  spec.boxes.push_back(
      BoxOnTable(spec, 0.02f, -0.01f, 0.055f, 0.12f, 0.06f, 2));
  const TestScene scene = RenderTestScene(spec);
  for (const ObjectHypothesis& h : scene.seg.objects) {
    ASSERT_EQ(h.surfels.size(), 1u);  // seen from above: the top face only
  }
  GraspOptions o;
  std::vector<Grasp> a, b;
  GraspSelectionStats stats;
  ASSERT_TRUE(SelectGrasps(scene.frame, scene.seg, o, &a, &stats).ok());
  o.grasp_object_outline = true;
  ASSERT_TRUE(SelectGrasps(scene.frame, scene.seg, o, &b, &stats).ok());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].p_g, b[k].p_g);
    EXPECT_EQ(a[k].q_g, b[k].q_g);
  }
}

}  // namespace
}  // namespace sg
