#include "algorithms/grouping/convexity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "algorithms/grouping/adjacency_graph.h"
#include "algorithms/grouping/object_grouping.h"
#include "datasets/synthetic/objects.h"
#include "datasets/synthetic/test_scenes.h"
#include "tests/algorithms/grouping/synthetic_scene.h"

namespace sg {
namespace {

// Geometry, adjacency and contact points of a rendered scene.
struct Prepared {
  testing::RenderedScene scene;
  std::vector<SurfelGeometry> geometry;
  AdjacencyGraph graph;

  ConvexityResult Test(Label a, Label b, const ConvexityOptions& o = {}) const {
    const int e = graph.Find(a, b);
    EXPECT_GE(e, 0) << a << "-" << b << " not adjacent";
    std::vector<Eigen::Vector3f> contacts;
    if (e >= 0) {
      for (std::uint32_t i : graph.edges[e].contact_pixels) {
        contacts.push_back(scene.frame.points[i]);
      }
    }
    return TestConvexity(geometry[a - 1], geometry[b - 1], contacts, o);
  }
};

Prepared Prepare(const testing::SceneBuilder& b, float noise, int stripes = 0) {
  Prepared p{b.Render(noise, 17, stripes), {}, {}};
  EXPECT_TRUE(GatherSurfelGeometry(p.scene.frame, p.scene.surfel_labels,
                                   p.scene.surfels, 2048, &p.geometry)
                  .ok());
  EXPECT_TRUE(BuildAdjacencyGraph(p.scene.frame, p.scene.surfel_labels,
                                  AdjacencyOptions(), &p.graph)
                  .ok());
  return p;
}

testing::SceneBuilder Table(int* table) {
  testing::SceneBuilder b(Eigen::Vector3f(0.0f, -0.75f, 0.65f),
                          Eigen::Vector3f(0.0f, 0.0f, 0.05f));
  *table = b.AddRectangle(0.0f, -0.6f, 0.6f, -0.35f, 0.6f);
  return b;
}

TEST(ConvexityTest, BoxFacesAreConvexAndTheTableConcave) {
  int table;
  testing::SceneBuilder b = Table(&table);
  const int box = b.AddBox({0.0f, 0.05f, 0.06f}, {0.16f, 0.10f, 0.12f}, 0.5f);
  for (float noise : {0.0f, 0.0015f}) {
    const Prepared p = Prepare(b, noise);
    const Label t = p.scene.SurfelsOf(table, 0).front();
    const Label top = p.scene.SurfelsOf(box, 5).front();
    const Label front = p.scene.SurfelsOf(box, 2).front();
    const ConvexityResult c = p.Test(top, front);
    EXPECT_EQ(c.relation, ShapeRelation::kConvex) << c.max_dp_m;
    EXPECT_EQ(c.lines_tested, 5);
    EXPECT_LT(c.max_dp_m, -0.01f);
    const ConvexityResult d = p.Test(t, front);
    EXPECT_EQ(d.relation, ShapeRelation::kConcave);
    // The box is 12 cm high: the line's midpoint is ~6 cm above the table.
    EXPECT_GT(d.max_dp_m, 0.04f);
    // Symmetric in the pair.
    EXPECT_EQ(p.Test(front, t).relation, d.relation);
    EXPECT_NEAR(p.Test(front, t).max_dp_m, d.max_dp_m, 1e-6f);
  }
}

TEST(ConvexityTest, ShortContactOfABoxOnTheTableStaysConcave) {
  // A box face standing on the table, touching it along only 1.3 cm (as a
  // box side on a box top in OSD learn22): 5 sections of 2.6 mm are thin
  // slabs whose own plane is undetermined, so they keep the surfels' planes
  // (min_section_plane_width_m) and the pair is concave, as along the whole
  // boundary.
  int table;
  testing::SceneBuilder b = Table(&table);
  const int box = b.AddBox({0.0f, 0.05f, 0.06f}, {0.16f, 0.10f, 0.12f}, 0.5f);
  const Prepared p = Prepare(b, 0.0015f);
  const Label front = p.scene.SurfelsOf(box, 2).front();
  Label floor = kUnlabeled;
  int e = -1;
  for (Label t : p.scene.SurfelsOf(table, 0)) {
    if (p.graph.Find(front, t) >= 0) floor = t, e = p.graph.Find(front, t);
  }
  ASSERT_GE(e, 0);
  std::vector<Eigen::Vector3f> all;
  for (std::uint32_t i : p.graph.edges[e].contact_pixels) {
    all.push_back(p.scene.frame.points[i]);
  }
  ASSERT_GT(all.size(), 20u);
  std::vector<Eigen::Vector3f> contacts;
  for (const Eigen::Vector3f& q : all) {
    if ((q - all[all.size() / 2]).norm() < 0.0065f) contacts.push_back(q);
  }
  ASSERT_GE(contacts.size(), 4u);
  const ConvexityResult r =
      TestConvexity(p.geometry[front - 1], p.geometry[floor - 1], contacts,
                    ConvexityOptions());
  EXPECT_EQ(r.lines_tested, 5);
  EXPECT_EQ(r.relation, ShapeRelation::kConcave) << "max d_p " << r.max_dp_m;
  ConvexityOptions bad;
  bad.min_section_plane_width_m = -1.0f;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
}

TEST(ConvexityTest, FewerThanAllLinesIsUndetermined) {
  // Two faces of a box touching in only a few contact points (a boundary
  // shorter than min_section_length_m gives one line): "merge when all 5
  // lines are convex" needs the 5 lines, so the pair is cut by default and
  // judged by its one line only with require_all_lines = false.
  int table;
  testing::SceneBuilder b = Table(&table);
  const int box = b.AddBox({0.0f, 0.05f, 0.06f}, {0.16f, 0.10f, 0.12f}, 0.5f);
  const Prepared p = Prepare(b, 0.0f);
  const Label top = p.scene.SurfelsOf(box, 5).front();
  const Label front = p.scene.SurfelsOf(box, 2).front();
  const int e = p.graph.Find(top, front);
  ASSERT_GE(e, 0);
  const Eigen::Vector3f contact =
      p.scene.frame.points[p.graph.edges[e].contact_pixels.front()];
  const std::vector<Eigen::Vector3f> few = {contact, contact};
  const ConvexityResult strict = TestConvexity(
      p.geometry[top - 1], p.geometry[front - 1], few, ConvexityOptions());
  EXPECT_EQ(strict.lines_tested, 1);
  EXPECT_EQ(strict.relation, ShapeRelation::kUndetermined);
  ConvexityOptions any;
  any.require_all_lines = false;
  const ConvexityResult lenient =
      TestConvexity(p.geometry[top - 1], p.geometry[front - 1], few, any);
  EXPECT_EQ(lenient.lines_tested, 1);
  EXPECT_NE(lenient.relation, ShapeRelation::kUndetermined);
}

TEST(ConvexityTest, CoplanarPiecesAreFlatNotRandom) {
  int table;
  const Prepared p = Prepare(Table(&table), 0.0015f, /*stripes=*/80);
  const std::vector<Label> pieces = p.scene.SurfelsOf(table, 0);
  ASSERT_GE(pieces.size(), 4u);
  int tested = 0;
  for (const AdjacencyEdge& e : p.graph.edges) {
    EXPECT_EQ(p.Test(e.a, e.b).relation, ShapeRelation::kFlat);
    ++tested;
  }
  EXPECT_GE(tested, 3);
  // The paper's strict d_p < 0 (tau = 0, strict maxima) calls noisy
  // co-planar pieces convex or concave by chance, never flat.
  ConvexityOptions strict;
  strict.tolerance_m = 0.0f;
  strict.outlier_fraction = 0.0f;
  for (const AdjacencyEdge& e : p.graph.edges) {
    EXPECT_NE(p.Test(e.a, e.b, strict).relation, ShapeRelation::kFlat);
  }
}

TEST(ConvexityTest, CylinderSideAndPartlyHiddenLidAreConvex) {
  int table;
  testing::SceneBuilder b = Table(&table);
  const int cyl = b.AddCylinder(0.0f, 0.05f, 0.05f, 0.0f, 0.15f);
  b.AddBox({0.0f, 0.05f, 0.185f}, {0.12f, 0.08f, 0.07f}, 0.35f);
  const Prepared p = Prepare(b, 0.0f);
  const Label side = p.scene.SurfelsOf(cyl, 0).front();
  Label lid = 0;
  for (Label l : p.scene.SurfelsOf(cyl, 1)) {
    if (p.geometry[l - 1].valid_point_count > 30) lid = l;
  }
  ASSERT_NE(lid, 0);
  EXPECT_EQ(p.Test(side, lid).relation, ShapeRelation::kConvex);
  // Against the side's whole-surfel (chord) plane the visible front rim of
  // the lid lies above it: the literal test calls the pair concave.
  ConvexityOptions global;
  global.section_planes = false;
  EXPECT_EQ(p.Test(side, lid, global).relation, ShapeRelation::kConcave);
}

TEST(ConvexityTest, FacesOfStackedBoxesTouchingAtACornerAreNotConvex) {
  // An upper box turned on a lower box and overhanging its front edge (as
  // in OSD learn22): the upper box's side faces cross the lower box's front
  // face only where they pass its top edge, so the two vertical faces touch
  // near a corner, and the contacts spread along the lower box's top edge,
  // across the crease of the two planes. Sections along the crease (the
  // planes' intersection) find no 5 lines there, so the pair is cut; along
  // the contacts' own axis (crease_sections = false) the sections are thin
  // slabs at the contact and the pair merged as convex.
  int table;
  testing::SceneBuilder b = Table(&table);
  const int lower = b.AddBox({0.0f, 0.05f, 0.05f}, {0.20f, 0.16f, 0.10f}, 0.0f);
  const int upper =
      b.AddBox({0.02f, 0.02f, 0.14f}, {0.16f, 0.12f, 0.08f}, 0.6f);
  const Prepared p = Prepare(b, 0.0015f);
  const Label front = p.scene.SurfelsOf(lower, 2).front();
  ConvexityOptions old;
  old.crease_sections = false;
  int corners = 0, old_merged = 0;
  for (int face : {0, 1, 2, 3}) {
    for (Label side : p.scene.SurfelsOf(upper, face)) {
      if (p.graph.Find(side, front) < 0) continue;
      ++corners;
      const ShapeRelation now = p.Test(side, front).relation;
      EXPECT_TRUE(now == ShapeRelation::kConcave ||
                  now == ShapeRelation::kUndetermined)
          << "face " << face << ": " << ShapeRelationName(now);
      const ShapeRelation then = p.Test(side, front, old).relation;
      old_merged +=
          then == ShapeRelation::kConvex || then == ShapeRelation::kFlat;
    }
  }
  EXPECT_GE(corners, 1);
  EXPECT_GE(old_merged, 1) << "the scene no longer shows the corner contact";
  // Faces of one box still meet along their crease: convex.
  const Label top = p.scene.SurfelsOf(lower, 5).front();
  EXPECT_EQ(p.Test(top, front).relation, ShapeRelation::kConvex);
}

// A bowl (synth::MakeBowl, radius 8 cm) on the table, seen from 50 deg
// above at 1 m, so that its inside is visible; the inside patch is cut into
// three surfels by image columns, as the surfel stage cuts osd-learn's
// bowls (learn35: four pieces, every pair concave by 29-41 mm). Labels:
// 1 table, 2 outer wall and rim, 3-5 the inside pieces left to right.
struct BowlPieces {
  Frame frame;
  SegmentationResult seg;
  std::vector<SurfelGeometry> geometry;
  AdjacencyGraph graph;

  ConvexityResult Test(Label a, Label b, const ConvexityOptions& o) const {
    const int e = graph.Find(a, b);
    EXPECT_GE(e, 0) << a << "-" << b << " not adjacent";
    std::vector<Eigen::Vector3f> contacts;
    if (e >= 0) {
      for (std::uint32_t i : graph.edges[e].contact_pixels) {
        contacts.push_back(frame.points[i]);
      }
    }
    return TestConvexity(geometry[a - 1], geometry[b - 1], contacts, o);
  }
};

BowlPieces MakeBowlPieces(bool kinect_noise) {
  synth::TestSceneOptions o;
  if (kinect_noise) {
    o.sensor_model = synth::SensorModelOptions();
    o.seed = 3;
  }
  synth::Scene scene = synth::CylinderOnTableScene(o);
  scene.objects = {synth::MakeBowl(0.08, synth::Material())};
  BowlPieces b;
  b.frame = synth::RenderTestScene(scene, o);
  const LabelImage& patches = *b.frame.ground_truth.patch_labels;
  const Label inside = synth::PatchLabel(scene, 0, 0, 1);
  int u0 = b.frame.width, u1 = -1;
  for (std::size_t i = 0; i < patches.data().size(); ++i) {
    if (patches.data()[i] != inside) continue;
    const int u = static_cast<int>(i % b.frame.width);
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
  }
  LabelImage labels(b.frame.width, b.frame.height);
  for (std::size_t i = 0; i < patches.data().size(); ++i) {
    const Label p = patches.data()[i];
    if (p == kUnlabeled || !Frame::IsValidPoint(b.frame.points[i])) continue;
    const int u = static_cast<int>(i % b.frame.width);
    labels.data()[i] = p == synth::kTablePatchLabel ? 1
                       : p == inside
                           ? 3 + std::min(2, 3 * (u - u0) / (u1 - u0 + 1))
                           : 2;
  }
  b.seg.surfel_labels = labels;
  EXPECT_TRUE(
      ComputeSurfelStats(b.frame, labels, nullptr, &b.seg.surfels).ok());
  EXPECT_EQ(b.seg.surfels.size(), 5u);
  EXPECT_TRUE(
      GatherSurfelGeometry(b.frame, labels, b.seg.surfels, 1024, &b.geometry)
          .ok());
  EXPECT_TRUE(
      BuildAdjacencyGraph(b.frame, labels, AdjacencyOptions(), &b.graph).ok());
  return b;
}

TEST(ConvexityTest, PiecesOfABowlsInsideJoinOnlyWithTangentPlanes) {
  ConvexityOptions tangent;
  tangent.tangent_planes = true;
  for (bool noise : {false, true}) {
    SCOPED_TRACE(noise ? "Kinect sensor model" : "exact");
    const BowlPieces b = MakeBowlPieces(noise);
    for (auto [x, y] : {std::pair<Label, Label>{3, 4}, {4, 5}}) {
      // The whole-surfel (chord) planes: a concave surface is concave.
      const ConvexityResult chord = b.Test(x, y, ConvexityOptions());
      EXPECT_EQ(chord.relation, ShapeRelation::kConcave) << x << "-" << y;
      EXPECT_GT(chord.max_dp_m, 0.01f);
      // Their tangent planes at the boundary: one smooth surface.
      const ConvexityResult smooth = b.Test(x, y, tangent);
      EXPECT_EQ(smooth.relation, ShapeRelation::kFlat) << x << "-" << y;
      EXPECT_TRUE(smooth.smooth_continuation);
    }
    // The whole method's grouping: one hypothesis for the inside with the
    // option, three without.
    for (bool on : {false, true}) {
      GroupingOptions g;
      g.convexity.tangent_planes = on;
      SegmentationResult seg = b.seg;
      ASSERT_TRUE(GroupSurfels(b.frame, g, &seg).ok());
      std::set<Label> inside;
      for (std::size_t i = 0; i < seg.surfel_labels.data().size(); ++i) {
        if (seg.surfel_labels.data()[i] >= 3) {
          inside.insert(seg.object_labels.data()[i]);
        }
      }
      EXPECT_EQ(inside.size(), on ? 1u : 3u);
    }
  }
}

TEST(ConvexityTest, TangentPlanesKeepCreasesBetweenObjects) {
  ConvexityOptions tangent;
  tangent.tangent_planes = true;
  int table;
  testing::SceneBuilder b = Table(&table);
  const int box = b.AddBox({0.0f, 0.05f, 0.06f}, {0.16f, 0.10f, 0.12f}, 0.5f);
  const int upper = b.AddBox({0.0f, 0.05f, 0.16f}, {0.08f, 0.06f, 0.08f}, 0.9f);
  for (float noise : {0.0f, 0.0015f}) {
    const Prepared p = Prepare(b, noise);
    const Label t = p.scene.SurfelsOf(table, 0).front();
    const Label top = p.scene.SurfelsOf(box, 5).front();
    const Label front = p.scene.SurfelsOf(box, 2).front();
    // The table's crease with the box and the box top's with the upper
    // box's faces stay concave; the box's own edge stays convex.
    EXPECT_EQ(p.Test(t, front, tangent).relation, ShapeRelation::kConcave);
    int tested = 0;
    for (int face : {0, 1, 2, 3}) {
      for (Label side : p.scene.SurfelsOf(upper, face)) {
        if (p.graph.Find(top, side) < 0) continue;
        if (p.geometry[side - 1].valid_point_count < 100) continue;
        EXPECT_EQ(p.Test(top, side, tangent).relation, ShapeRelation::kConcave)
            << "upper face " << face;
        ++tested;
      }
    }
    EXPECT_GE(tested, 2) << "two side faces of the upper box are seen";
    EXPECT_EQ(p.Test(top, front, tangent).relation, ShapeRelation::kConvex);
  }
}

TEST(ConvexityTest, WithoutPlaneIsUndetermined) {
  SurfelGeometry a, b;
  a.points_m = {{0, 0, 1}};
  b.points_m = {{0.001f, 0, 1}};
  const ConvexityResult r = TestConvexity(a, b, {}, ConvexityOptions());
  EXPECT_EQ(r.relation, ShapeRelation::kUndetermined);
  EXPECT_EQ(r.lines_tested, 0);
  EXPECT_STREQ(ShapeRelationName(r.relation), "undetermined");
}

TEST(ConvexityTest, OptionValidation) {
  std::string why;
  EXPECT_TRUE(ConvexityOptions().IsValid(&why));
  ConvexityOptions o;
  o.outlier_fraction = 0.5f;
  EXPECT_FALSE(o.IsValid(&why));
  o = ConvexityOptions();
  o.tolerance_m = -0.001f;
  EXPECT_FALSE(o.IsValid(&why));
  o = ConvexityOptions();
  o.num_lines = 0;
  EXPECT_FALSE(o.IsValid(&why));
  o = ConvexityOptions();
  o.min_crease_angle_rad = -0.1f;
  EXPECT_FALSE(o.IsValid(&why));
  o = ConvexityOptions();
  o.tangent_band_m = 0.0f;
  EXPECT_FALSE(o.IsValid(&why));
  o = ConvexityOptions();
  o.max_tangent_angle_rad = 2.0f;
  EXPECT_FALSE(o.IsValid(&why));
  o = ConvexityOptions();
  o.tangent_tolerance_m = -0.001f;
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace sg
