#include "algorithms/grouping/object_grouping.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "algorithms/grouping/coplanarity.h"
#include "algorithms/grouping/surfel_stats.h"

#include "tests/algorithms/grouping/synthetic_scene.h"

namespace sg {
namespace {

using testing::LabelsCovering;
using testing::RenderedScene;
using testing::SamePartition;
using testing::SceneBuilder;

constexpr float kKinectNoise = 0.0015f;  // sigma at 1 m, metres

SceneBuilder TableScene(int* table) {
  SceneBuilder b(Eigen::Vector3f(0.0f, -0.75f, 0.65f),
                 Eigen::Vector3f(0.0f, 0.0f, 0.05f));
  *table = b.AddRectangle(0.0f, -0.6f, 0.6f, -0.35f, 0.6f);
  return b;
}

SegmentationResult Group(const RenderedScene& s,
                         const GroupingOptions& options = GroupingOptions()) {
  SegmentationResult r;
  r.surfel_labels = s.surfel_labels;
  r.surfels = s.surfels;
  const Status st = GroupSurfels(s.frame, options, &r);
  EXPECT_TRUE(st.ok()) << st.ToString();
  return r;
}

const ObjectHypothesis* HypothesisOf(const SegmentationResult& r,
                                     const RenderedScene& s, int object) {
  for (std::size_t i = 0; i < s.object_ids.size(); ++i) {
    if (s.object_ids[i] == object && r.object_labels[i] != kUnlabeled) {
      return &r.objects[r.object_labels[i] - 1];
    }
  }
  return nullptr;
}

void ExpectObjectsSeparate(const RenderedScene& s, const SegmentationResult& r,
                           int table) {
  EXPECT_TRUE(SamePartition(
      r.object_labels,
      s.ObjectIdsWithoutFragments(GroupingOptions().min_surfel_points)))
      << r.message;
  const ObjectHypothesis* t = HypothesisOf(r, s, table);
  ASSERT_NE(t, nullptr);
  EXPECT_TRUE(t->is_support) << r.message;
  int support = 0;
  for (const ObjectHypothesis& h : r.objects) support += h.is_support;
  EXPECT_EQ(support, 1);
}

TEST(ObjectGroupingTest, TwoFacesOfOneBoxMerge) {
  int table;
  SceneBuilder b = TableScene(&table);
  const int box = b.AddBox({0.0f, 0.05f, 0.06f}, {0.16f, 0.10f, 0.12f}, 0.5f);
  for (float noise : {0.0f, kKinectNoise}) {
    const RenderedScene s = b.Render(noise, 7);
    int box_surfels = 0;
    for (const auto& [label, src] : s.source) box_surfels += src.first == box;
    ASSERT_GE(box_surfels, 3);  // two sides and the top
    const SegmentationResult r = Group(s);
    EXPECT_EQ(LabelsCovering(r.object_labels, s.object_ids, box), 1)
        << r.message;
    ExpectObjectsSeparate(s, r, table);
  }
}

TEST(ObjectGroupingTest, BoxOnCylinderStaysSeparate) {
  int table;
  SceneBuilder b = TableScene(&table);
  b.AddCylinder(0.0f, 0.05f, 0.05f, 0.0f, 0.15f);
  b.AddBox({0.0f, 0.05f, 0.185f}, {0.12f, 0.08f, 0.07f}, 0.35f);
  for (float noise : {0.0f, kKinectNoise}) {
    ExpectObjectsSeparate(b.Render(noise, 3), Group(b.Render(noise, 3)), table);
  }
}

TEST(ObjectGroupingTest, SmallerBoxOnBoxStaysSeparate) {
  int table;
  SceneBuilder b = TableScene(&table);
  b.AddBox({0.0f, 0.05f, 0.05f}, {0.2f, 0.16f, 0.10f}, 0.4f);
  b.AddBox({0.0f, 0.05f, 0.14f}, {0.10f, 0.08f, 0.08f}, 0.7f);
  for (float noise : {0.0f, kKinectNoise}) {
    ExpectObjectsSeparate(b.Render(noise, 5), Group(b.Render(noise, 5)), table);
  }
}

TEST(ObjectGroupingTest, CylinderOnBoxStaysSeparate) {
  int table;
  SceneBuilder b = TableScene(&table);
  b.AddBox({0.0f, 0.05f, 0.05f}, {0.2f, 0.16f, 0.10f}, 0.3f);
  b.AddCylinder(0.0f, 0.05f, 0.04f, 0.10f, 0.25f);
  for (float noise : {0.0f, kKinectNoise}) {
    ExpectObjectsSeparate(b.Render(noise, 9), Group(b.Render(noise, 9)), table);
  }
}

TEST(ObjectGroupingTest, TableSplitByOccluderMergesByCoplanarity) {
  int table;
  SceneBuilder b = TableScene(&table);
  // A pole between the camera and the table cuts the table in two parts.
  b.AddBox({0.0f, -0.45f, 0.3f}, {0.06f, 0.04f, 1.2f}, 0.0f);
  b.AddBox({-0.25f, 0.1f, 0.05f}, {0.1f, 0.1f, 0.1f}, 0.3f);
  for (float noise : {0.0f, kKinectNoise}) {
    const RenderedScene s = b.Render(noise, 11);
    ASSERT_EQ(s.SurfelsOf(table, 0).size(), 2u);
    EXPECT_EQ(LabelsCovering(Group(s).object_labels, s.object_ids, table), 1);
    GroupingOptions no_coplanarity;
    no_coplanarity.use_coplanarity = false;
    EXPECT_EQ(LabelsCovering(Group(s, no_coplanarity).object_labels,
                             s.object_ids, table),
              2);
  }
}

TEST(ObjectGroupingTest, BoxSplitByAnOccluderJoinsOnlyWithOccludedParts) {
  // A long box behind a tall thin one: its top and front are each seen in
  // two parts, every part folded (convex) with the other face of its side,
  // so the paper's co-planarity (surfels without a convex relation) cannot
  // join them; with occluded_parts the tops (and fronts) are co-planar and
  // the image gap between them is covered by the nearer box.
  int table;
  SceneBuilder b = TableScene(&table);
  const int box = b.AddBox({0.0f, 0.10f, 0.05f}, {0.30f, 0.10f, 0.10f}, 0.0f);
  const int pole = b.AddBox({0.0f, -0.03f, 0.11f}, {0.04f, 0.04f, 0.22f}, 0.0f);
  GroupingOptions occluded;
  occluded.coplanarity.occluded_parts = true;
  const RenderedScene s = b.Render(kKinectNoise, 11);
  ASSERT_EQ(s.SurfelsOf(box, 5).size(), 2u) << "the top is seen in two parts";
  EXPECT_EQ(LabelsCovering(Group(s).object_labels, s.object_ids, box), 2);
  const SegmentationResult r = Group(s, occluded);
  EXPECT_EQ(LabelsCovering(r.object_labels, s.object_ids, box), 1) << r.message;
  EXPECT_NE(HypothesisOf(r, s, box), HypothesisOf(r, s, pole));
  EXPECT_NE(HypothesisOf(r, s, box), HypothesisOf(r, s, table));
}

TEST(ObjectGroupingTest, EqualBoxesSideBySideStaySeparateWithOccludedParts) {
  // Two boxes of equal height with the table seen between them: their tops
  // and fronts are co-planar, but the gap shows the table behind their
  // plane, so they are not parts of one occluded object.
  int table;
  SceneBuilder b = TableScene(&table);
  const int left = b.AddBox({-0.10f, 0.10f, 0.05f}, {0.12f, 0.10f, 0.10f}, 0.0f);
  const int right = b.AddBox({0.10f, 0.10f, 0.05f}, {0.12f, 0.10f, 0.10f}, 0.0f);
  GroupingOptions occluded;
  occluded.coplanarity.occluded_parts = true;
  const RenderedScene s = b.Render(kKinectNoise, 11);
  const Label top_l = s.SurfelsOf(left, 5).front();
  const Label top_r = s.SurfelsOf(right, 5).front();
  // The tops pass the co-planarity test itself; only the gap keeps them apart.
  std::vector<SurfelGeometry> g;
  ASSERT_TRUE(GatherSurfelGeometry(s.frame, s.surfel_labels, s.surfels, 1024, &g).ok());
  ASSERT_TRUE(TestCoplanarity(g[top_l - 1], g[top_r - 1], CoplanarityOptions()).coplanar);
  const SegmentationResult r = Group(s, occluded);
  std::map<Label, std::set<int>> objects_of;
  for (std::size_t i = 0; i < s.object_ids.size(); ++i) {
    if (r.object_labels[i] != kUnlabeled && s.object_ids[i] != kUnlabeled) {
      objects_of[r.object_labels[i]].insert(s.object_ids[i]);
    }
  }
  for (const auto& [label, objects] : objects_of) {
    EXPECT_FALSE(objects.count(left) && objects.count(right)) << r.message;
  }
}

TEST(ObjectGroupingTest, OverSegmentedFacesMergeBack) {
  int table;
  SceneBuilder b = TableScene(&table);
  b.AddBox({0.1f, 0.05f, 0.06f}, {0.16f, 0.10f, 0.12f}, 0.5f);
  b.AddCylinder(-0.15f, 0.1f, 0.05f, 0.0f, 0.15f);
  const RenderedScene s = b.Render(kKinectNoise, 13, /*stripe_px=*/40);
  EXPECT_GT(s.surfels.size(), 20u);
  const SegmentationResult r = Group(s);
  ExpectObjectsSeparate(s, r, table);
}

TEST(ObjectGroupingTest, DeterministicOutput) {
  int table;
  SceneBuilder b = TableScene(&table);
  b.AddBox({0.0f, 0.05f, 0.05f}, {0.2f, 0.16f, 0.10f}, 0.4f);
  b.AddBox({0.0f, 0.05f, 0.14f}, {0.10f, 0.08f, 0.08f}, 0.7f);
  const RenderedScene s = b.Render(kKinectNoise, 21, 60);
  const SegmentationResult r1 = Group(s), r2 = Group(s);
  EXPECT_EQ(r1.object_labels.data(), r2.object_labels.data());
  ASSERT_EQ(r1.objects.size(), r2.objects.size());
  for (std::size_t o = 0; o < r1.objects.size(); ++o) {
    EXPECT_EQ(r1.objects[o].surfels, r2.objects[o].surfels);
    EXPECT_EQ(r1.objects[o].is_support, r2.objects[o].is_support);
  }
}

TEST(ObjectGroupingTest, HypothesesDescribeTheLabelImage) {
  int table;
  SceneBuilder b = TableScene(&table);
  b.AddBox({0.0f, 0.05f, 0.06f}, {0.16f, 0.10f, 0.12f}, 0.5f);
  const RenderedScene s = b.Render(kKinectNoise, 2);
  const SegmentationResult r = Group(s);
  ASSERT_EQ(r.objects.size(), 2u);
  std::size_t total = 0;
  for (const ObjectHypothesis& h : r.objects) {
    std::size_t count = 0;
    for (int v = 0; v < s.frame.height; ++v) {
      for (int u = 0; u < s.frame.width; ++u) {
        if (r.object_labels.at(u, v) != h.label) continue;
        ++count;
        EXPECT_GE(u, h.min_u_px);
        EXPECT_LE(u, h.max_u_px);
        EXPECT_GE(v, h.min_v_px);
        EXPECT_LE(v, h.max_v_px);
      }
    }
    EXPECT_EQ(count, h.pixel_count);
    total += count;
  }
  for (std::size_t i = 0; i < s.surfel_labels.size(); ++i) {
    EXPECT_EQ(s.surfel_labels[i] == kUnlabeled,
              r.object_labels[i] == kUnlabeled);
  }
  EXPECT_EQ(r.timings.back().stage, "grouping");
  EXPECT_GT(total, 0u);
}

TEST(ObjectGroupingTest, EmptyOrMismatchedInputFails) {
  SegmentationResult r;
  Frame empty = Frame::Allocate("empty", 8, 6);
  r.surfel_labels = LabelImage(8, 6);
  EXPECT_EQ(GroupSurfels(empty, GroupingOptions(), &r).code(),
            StatusCode::kFailedPrecondition);
  int table;
  const RenderedScene s = TableScene(&table).Render();
  SegmentationResult no_surfels;
  no_surfels.surfel_labels = s.surfel_labels;
  EXPECT_EQ(GroupSurfels(s.frame, GroupingOptions(), &no_surfels).code(),
            StatusCode::kFailedPrecondition);
  SegmentationResult wrong_size;
  wrong_size.surfel_labels = LabelImage(4, 4, 1);
  wrong_size.surfels = s.surfels;
  EXPECT_EQ(GroupSurfels(s.frame, GroupingOptions(), &wrong_size).code(),
            StatusCode::kInvalidArgument);
}

TEST(ObjectGroupingTest, OptionValidation) {
  {
    GroupingOptions o;
    o.coplanarity.occluder_margin_m = -0.01f;
    std::string why;
    EXPECT_FALSE(o.IsValid(&why));
  }
  std::string why;
  EXPECT_TRUE(GroupingOptions().IsValid(&why));
  GroupingOptions o;
  o.convexity.num_lines = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("num_lines"), std::string::npos);
  o = GroupingOptions();
  o.adjacency.max_distance_m = -1.0f;
  EXPECT_FALSE(o.IsValid(&why));
  o = GroupingOptions();
  o.coplanarity.min_intersection = 1.5f;
  EXPECT_FALSE(o.IsValid(&why));
  o = GroupingOptions();
  o.support.min_resting_objects = 0;
  EXPECT_FALSE(o.IsValid(&why));
  int table;
  const RenderedScene s = TableScene(&table).Render();
  SegmentationResult r;
  r.surfel_labels = s.surfel_labels;
  r.surfels = s.surfels;
  o.support.min_resting_objects = 0;
  EXPECT_EQ(GroupSurfels(s.frame, o, &r).code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace sg
