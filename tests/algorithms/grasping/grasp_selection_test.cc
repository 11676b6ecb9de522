#include "algorithms/grasping/grasp_selection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "eval/grasp_metrics.h"
#include "tests/algorithms/grasping/grasp_test_scenes.h"

namespace sg {
namespace {

using testing::BoxOnTable;
using testing::RenderTestScene;
using testing::TestCylinder;
using testing::TestScene;
using testing::TestSceneSpec;

std::vector<Grasp> Select(const TestScene& scene, GraspSelectionStats* stats,
                          const GraspOptions& options = GraspOptions()) {
  std::vector<Grasp> grasps;
  const Status s =
      SelectGrasps(scene.frame, scene.seg, options, &grasps, stats);
  EXPECT_TRUE(s.ok()) << s.ToString();
  return grasps;
}

void ExpectWellFormed(const Grasp& g, const GraspOptions& o) {
  const Eigen::Matrix3f& L = g.L_r;
  EXPECT_TRUE((L.transpose() * L).isIdentity(1e-4f));
  EXPECT_NEAR(L.determinant(), 1.0f, 1e-4f);
  EXPECT_TRUE(L.col(0).isApprox((g.q_g - g.p_g).normalized(), 1e-4f));
  const Eigen::Matrix3f R = g.T_camera_gripper.linear();
  EXPECT_TRUE((R.transpose() * R).isIdentity(1e-4f));
  EXPECT_NEAR(R.determinant(), 1.0f, 1e-4f);
  const Eigen::Vector3f p_m = 0.5f * (g.p_g + g.q_g);
  EXPECT_TRUE(g.T_camera_gripper.translation().isApprox(p_m, 1e-5f));
  EXPECT_TRUE(g.approach_point_m.isApprox(
      p_m + o.approach_distance_m * L.col(2), 1e-5f));
  EXPECT_TRUE(g.approach_dir.isApprox(-L.col(2), 1e-5f));
  EXPECT_LT(L.col(2).dot(p_m), 0.0f);  // z faces the camera
  EXPECT_LE(g.width_m, o.max_opening_m);
  EXPECT_NEAR(g.width_m, (g.q_g - g.p_g).norm(), 1e-5f);
  EXPECT_FLOAT_EQ(g.pregrasp_opening_m, o.max_opening_m);
  EXPECT_GT(g.score, 0.0f);
  EXPECT_LE(g.score, 1.0f);
  // Cornell rectangle: first edge along the closing direction.
  const Eigen::Vector2f e01 = g.rect_px[1] - g.rect_px[0];
  const Eigen::Vector2f closing = (g.pixel_q - g.pixel_g).normalized();
  EXPECT_GT(e01.normalized().dot(closing), 0.999f);
  EXPECT_GT(e01.norm(), (g.pixel_q - g.pixel_g).norm());
  EXPECT_NEAR((g.rect_px[2] - g.rect_px[1]).dot(closing), 0.0f, 1e-3f);
  const float finger_px = 525.0f * o.finger_width_m / p_m.z();
  EXPECT_NEAR((g.rect_px[2] - g.rect_px[1]).norm(), finger_px, 0.01f);
}

TEST(GraspSelectionTest, BoxIsGraspedAcrossItsNarrowFaces) {
  TestSceneSpec spec;
  spec.boxes.push_back(
      BoxOnTable(spec, 0.02f, -0.01f, 0.055f, 0.12f, 0.06f, 2));
  const auto scene = RenderTestScene(spec);
  GraspSelectionStats stats;
  const auto grasps = Select(scene, &stats);
  ASSERT_EQ(grasps.size(), 1u) << stats.message;
  const Grasp& g = grasps[0];
  EXPECT_EQ(g.object, 2);
  EXPECT_NEAR(g.width_m, 0.055f, 0.005f);
  EXPECT_NEAR(std::abs(g.L_r.col(0).x()), 1.0f, 1e-3f);
  EXPECT_NEAR(g.p_g.z(), 0.74f, 1e-3f);  // on the top face
  EXPECT_NEAR(g.q_g.z(), 0.74f, 1e-3f);
  // Closest to the face's mean: the middle of the long edges.
  EXPECT_NEAR(0.5f * (g.p_g.y() + g.q_g.y()), -0.01f, 0.003f);
  EXPECT_NEAR(g.L_r.col(2).z(), -1.0f, 1e-4f);
  ExpectWellFormed(g, GraspOptions());
  EXPECT_EQ(stats.objects, 1);
  EXPECT_EQ(stats.objects_with_grasp, 1);
}

TEST(GraspSelectionTest, RankDistanceKnownAnswers) {
  Surfel s;
  s.centroid_m = Eigen::Vector3f(0.0f, 0.0f, 0.7f);
  GraspOptions o;
  // A 6 cm chord whose midpoint is 3 cm from the mean (4 cm along z is
  // irrelevant: only the distances count).
  const Eigen::Vector3f p(-0.03f, 0.03f, 0.7f), q(0.03f, 0.03f, 0.7f);
  EXPECT_NEAR(GraspRankDistanceM(p, q, s, o), 0.03f, 1e-6f);
  o.rank_distance = GraspRankDistance::kGraspPoints;
  // Both grasping points are sqrt(3^2 + 3^2) cm from the mean.
  EXPECT_NEAR(GraspRankDistanceM(p, q, s, o), std::sqrt(0.0018f), 1e-6f);
  // A chord through the mean: its half width.
  const Eigen::Vector3f a(-0.02f, 0.0f, 0.7f), b(0.02f, 0.0f, 0.7f);
  EXPECT_NEAR(GraspRankDistanceM(a, b, s, o), 0.02f, 1e-6f);
}

TEST(GraspSelectionTest, GraspPointRankingTakesTheShortChordThroughTheCentre) {
  // 4 x 7 cm top face: both chords through its centre fit the 8.5 cm
  // gripper. With the grasping points' distance to the mean the short one
  // ranks first, and the score says so.
  TestSceneSpec spec;
  spec.boxes.push_back(BoxOnTable(spec, 0.0f, 0.0f, 0.07f, 0.04f, 0.05f, 2));
  const auto scene = RenderTestScene(spec);
  GraspOptions o;
  o.rank_distance = GraspRankDistance::kGraspPoints;
  GraspSelectionStats stats;
  const auto grasps = Select(scene, &stats, o);
  ASSERT_EQ(grasps.size(), 1u) << stats.message;
  EXPECT_NEAR(grasps[0].width_m, 0.04f, 0.005f);
  EXPECT_NEAR(std::abs(grasps[0].L_r.col(0).y()), 1.0f, 0.01f);
  EXPECT_NEAR(grasps[0].score, 1.0f / (1.0f + 0.02f / o.score_scale_m), 0.02f);
  ExpectWellFormed(grasps[0], o);
}

TEST(GraspSelectionTest, RectangleMeetsTheCornellMetricsContract) {
  TestSceneSpec spec;
  // The narrow side is along y: the closing direction is vertical.
  spec.boxes.push_back(BoxOnTable(spec, 0.0f, 0.0f, 0.12f, 0.05f, 0.06f, 2));
  const auto scene = RenderTestScene(spec);
  GraspSelectionStats stats;
  const auto grasps = Select(scene, &stats);
  ASSERT_EQ(grasps.size(), 1u) << stats.message;
  const GraspRectangle r = eval::ToGraspRectangle(grasps[0]);
  const Eigen::Vector2f closing = grasps[0].pixel_q - grasps[0].pixel_g;
  EXPECT_LT(eval::GraspAngleDifferenceRad(r.AngleRad(),
                                          std::atan2(closing.y(), closing.x())),
            1e-4f);
  // Within the 2 deg symmetry tolerance (pairs may be one pixel askew).
  EXPECT_NEAR(std::abs(r.AngleRad()), std::numbers::pi_v<float> / 2, 0.04f);
  EXPECT_NEAR(eval::RectangleIou(r, r), 1.0, 1e-6);
  EXPECT_TRUE(r.Center().isApprox(
      0.5f * (grasps[0].pixel_g + grasps[0].pixel_q), 1e-4f));
  // Opening side: the 5 cm box plus 2 x 1 cm margins at 0.74 m.
  EXPECT_NEAR(r.OpeningPx(), 525.0f * 0.07f / 0.74f, 3.0f);
}

TEST(GraspSelectionTest, BoxRotatedInTheImageIsGraspedAcrossItsNarrowFaces) {
  for (float roll_deg : {20.0f, 45.0f, 70.0f}) {
    TestSceneSpec spec;
    spec.roll_rad = roll_deg * std::numbers::pi_v<float> / 180.0f;
    spec.boxes.push_back(
        BoxOnTable(spec, 0.02f, -0.01f, 0.055f, 0.12f, 0.06f, 2));
    const auto scene = RenderTestScene(spec);
    GraspSelectionStats stats;
    const auto grasps = Select(scene, &stats);
    ASSERT_EQ(grasps.size(), 1u) << roll_deg << " deg: " << stats.message;
    EXPECT_NEAR(grasps[0].width_m, 0.055f, 0.005f) << roll_deg;
    // The box's narrow axis (scene x) seen in the camera frame.
    const Eigen::Vector3f narrow(std::cos(spec.roll_rad),
                                 std::sin(spec.roll_rad), 0);
    EXPECT_GT(std::abs(grasps[0].L_r.col(0).dot(narrow)), 0.998f) << roll_deg;
    ExpectWellFormed(grasps[0], GraspOptions());
  }
}

TEST(GraspSelectionTest, StandingCylinderIsGraspedAcrossItsDiameter) {
  TestSceneSpec spec;
  spec.cylinders.push_back(
      {Eigen::Vector3f(-0.03f, 0.02f, 0.74f), 2, 0.03f, 0.06f, 2});
  const auto scene = RenderTestScene(spec);
  GraspSelectionStats stats;
  const auto grasps = Select(scene, &stats);
  ASSERT_EQ(grasps.size(), 1u) << stats.message;
  const Grasp& g = grasps[0];
  EXPECT_NEAR(g.width_m, 0.06f, 0.005f);
  const Eigen::Vector3f p_m = 0.5f * (g.p_g + g.q_g);
  EXPECT_NEAR(p_m.x(), -0.03f, 0.003f);  // through the axis
  EXPECT_NEAR(p_m.y(), 0.02f, 0.003f);
  ExpectWellFormed(g, GraspOptions());
}

TEST(GraspSelectionTest, LyingCylinderIsGraspedAcrossItsAxis) {
  TestSceneSpec spec;
  spec.cylinders.push_back(
      {Eigen::Vector3f(0.0f, 0.03f, 0.77f), 0, 0.03f, 0.08f, 2});
  const auto scene = RenderTestScene(spec);
  GraspSelectionStats stats;
  const auto grasps = Select(scene, &stats);
  ASSERT_EQ(grasps.size(), 1u) << stats.message;
  const Grasp& g = grasps[0];
  EXPECT_NEAR(g.width_m, 0.06f, 0.005f);
  EXPECT_LT(std::abs(g.L_r.col(0).x()), 0.05f);  // closing across the axis
  const Eigen::Vector3f p_m = 0.5f * (g.p_g + g.q_g);
  EXPECT_NEAR(p_m.x(), 0.0f, 0.005f);
  ExpectWellFormed(g, GraspOptions());
}

TEST(GraspSelectionTest, GraspHittingATallerNeighbourIsRejected) {
  TestSceneSpec spec;
  // A 5.5 x 5.5 cm box: pairs exist across x and across y. Across x the +x
  // finger would land on a box 5 mm taller, 3 mm away.
  spec.boxes.push_back(BoxOnTable(spec, 0.0f, 0.0f, 0.055f, 0.055f, 0.05f, 2));
  spec.boxes.push_back(
      BoxOnTable(spec, 0.0275f + 0.003f + 0.03f, 0.0f, 0.06f, 0.2f, 0.055f, 3));
  const auto scene = RenderTestScene(spec);
  GraspSelectionStats stats;
  const auto grasps = Select(scene, &stats);
  const Grasp* on_small = nullptr;
  for (const Grasp& g : grasps) {
    if (g.object == 2) on_small = &g;
  }
  ASSERT_NE(on_small, nullptr) << stats.message;
  EXPECT_NEAR(std::abs(on_small->L_r.col(0).y()), 1.0f, 1e-3f);  // across y
  EXPECT_GT(stats.rejected, 0);

  // Without the neighbour, the x and y pairs tie on distance; the neighbour
  // is what removes the x-direction grasps: all of them are rejected.
  std::vector<Grasp> candidates;
  for (Label id : scene.seg.objects[1].surfels) {
    const Surfel& s = scene.seg.surfels[id - 1];
    if (s.mean_normal.z() > -0.99f) continue;
    ASSERT_TRUE(GenerateSurfelGrasps(scene.frame, scene.seg.surfel_labels, s, 2,
                                     GraspOptions(), &candidates, nullptr)
                    .ok());
  }
  int across_x = 0;
  for (const Grasp& c : candidates) {
    if (std::abs(c.L_r.col(0).x()) < 0.99f) continue;
    ++across_x;
    bool free = true;
    ASSERT_TRUE(GraspIsCollisionFree(scene.frame, scene.seg.surfel_labels, c,
                                     GraspOptions(), &free)
                    .ok());
    EXPECT_FALSE(free);
  }
  EXPECT_GT(across_x, 10);
}

TEST(GraspSelectionTest, StackedBoxesEachGetAGraspAndTheSupportNone) {
  TestSceneSpec spec;
  spec.boxes.push_back(BoxOnTable(spec, 0.0f, 0.0f, 0.08f, 0.16f, 0.05f, 2));
  auto top = BoxOnTable(spec, 0.0f, 0.02f, 0.05f, 0.05f, 0.04f, 3);
  top.min_m.z() -= 0.05f;
  top.max_m.z() -= 0.05f;  // resting on the lower box
  spec.boxes.push_back(top);
  const auto scene = RenderTestScene(spec);
  GraspSelectionStats stats;
  const auto grasps = Select(scene, &stats);
  ASSERT_EQ(grasps.size(), 2u) << stats.message;
  for (const Grasp& g : grasps) {
    EXPECT_NE(g.object, 1);  // the table
    ExpectWellFormed(g, GraspOptions());
    const float expected = g.object == 2 ? 0.08f : 0.05f;
    EXPECT_NEAR(g.width_m, expected, 0.005f);
  }
  EXPECT_GE(grasps[0].score, grasps[1].score);
}

TEST(GraspSelectionTest, NoGraspIsWiderThanTheGripper) {
  TestSceneSpec spec;
  spec.boxes.push_back(BoxOnTable(spec, -0.1f, 0.0f, 0.10f, 0.12f, 0.05f, 2));
  spec.boxes.push_back(BoxOnTable(spec, 0.1f, 0.0f, 0.09f, 0.04f, 0.05f, 3));
  spec.cylinders.push_back(
      {Eigen::Vector3f(0.0f, 0.12f, 0.76f), 2, 0.045f, 0.04f, 4});
  const auto scene = RenderTestScene(spec);
  for (float opening : {0.085f, 0.05f}) {
    GraspOptions o;
    o.max_opening_m = opening;
    GraspSelectionStats stats;
    for (const Grasp& g : Select(scene, &stats, o)) {
      EXPECT_LE(g.width_m, opening);
      EXPECT_NE(g.object, 2);  // 10 x 12 cm fits nowhere
      ExpectWellFormed(g, o);
    }
  }
}

// TopGraspRule orders the per-object grasps: a small box at the image centre
// and a larger one off-centre.
TEST(GraspSelectionTest, TopGraspRuleOrdersTheObjects) {
  TestSceneSpec spec;
  spec.boxes.push_back(BoxOnTable(spec, 0.0f, 0.0f, 0.04f, 0.04f, 0.05f, 2));
  spec.boxes.push_back(BoxOnTable(spec, 0.15f, 0.0f, 0.06f, 0.12f, 0.05f, 3));
  const auto scene = RenderTestScene(spec);
  GraspOptions o;
  GraspSelectionStats stats;
  o.top_grasp_rule = TopGraspRule::kNearestImageCentre;
  std::vector<Grasp> grasps = Select(scene, &stats, o);
  ASSERT_EQ(grasps.size(), 2u) << stats.message;
  EXPECT_EQ(grasps[0].object, 2);
  o.top_grasp_rule = TopGraspRule::kLargestObject;
  grasps = Select(scene, &stats, o);
  ASSERT_EQ(grasps.size(), 2u) << stats.message;
  EXPECT_EQ(grasps[0].object, 3);
}

// A box absorbed into the support hypothesis gets no grasp by default and
// a grasp with grasp_support_minor_surfels (the plane, the largest surfel,
// still none).
TEST(GraspSelectionTest, SupportMinorSurfelsAreGraspedOnlyWhenAsked) {
  TestSceneSpec spec;
  spec.boxes.push_back(BoxOnTable(spec, 0.0f, 0.0f, 0.05f, 0.05f, 0.05f, 2));
  auto scene = RenderTestScene(spec);
  ObjectHypothesis* support = nullptr;
  std::vector<ObjectHypothesis> kept;
  for (ObjectHypothesis& o : scene.seg.objects) {
    if (o.is_support) kept.insert(kept.begin(), o);
  }
  ASSERT_EQ(kept.size(), 1u);
  support = &kept.front();
  for (const ObjectHypothesis& o : scene.seg.objects) {
    if (o.is_support) continue;
    for (Label id : o.surfels) support->surfels.push_back(id);
  }
  scene.seg.objects = kept;
  GraspSelectionStats stats;
  EXPECT_TRUE(Select(scene, &stats).empty());
  GraspOptions o;
  o.grasp_support_minor_surfels = true;
  const std::vector<Grasp> grasps = Select(scene, &stats, o);
  ASSERT_FALSE(grasps.empty()) << stats.message;
  EXPECT_NEAR(grasps[0].width_m, 0.05f, 0.005f);
}

TEST(GraspSelectionTest, FrameWithoutObjectsGivesOkAndAMessage) {
  TestSceneSpec spec;
  const auto scene = RenderTestScene(spec);  // the table only
  GraspSelectionStats stats;
  const auto grasps = Select(scene, &stats);
  EXPECT_TRUE(grasps.empty());
  EXPECT_NE(stats.message.find("no graspable object"), std::string::npos);
  SegmentationResult empty = scene.seg;
  empty.objects.clear();
  std::vector<Grasp> out(3);
  ASSERT_TRUE(
      SelectGrasps(scene.frame, empty, GraspOptions(), &out, &stats).ok());
  EXPECT_TRUE(out.empty());
  EXPECT_NE(stats.message.find("no graspable object"), std::string::npos);
}

TEST(GraspSelectionTest, RejectsBadInputs) {
  TestSceneSpec spec;
  spec.boxes.push_back(BoxOnTable(spec, 0.0f, 0.0f, 0.05f, 0.05f, 0.05f, 2));
  const auto scene = RenderTestScene(spec);
  std::vector<Grasp> grasps;
  GraspSelectionStats stats;
  SegmentationResult bad = scene.seg;
  bad.surfel_labels = LabelImage(4, 4);
  Status s = SelectGrasps(scene.frame, bad, GraspOptions(), &grasps, &stats);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("test-scene"), std::string::npos);
  bad = scene.seg;
  bad.objects[1].surfels.push_back(999);
  s = SelectGrasps(scene.frame, bad, GraspOptions(), &grasps, &stats);
  EXPECT_NE(s.message().find("999"), std::string::npos);
  GraspOptions o;
  o.finger_width_m = 0;
  EXPECT_EQ(SelectGrasps(scene.frame, scene.seg, o, &grasps, &stats).code(),
            StatusCode::kInvalidArgument);
  Frame empty = Frame::Allocate("empty", 0, 0);
  SegmentationResult no_seg;
  EXPECT_EQ(SelectGrasps(empty, no_seg, GraspOptions(), &grasps, &stats).code(),
            StatusCode::kFailedPrecondition);
}

TEST(GraspSelectionTest, KinectLikeDepthNoiseStillGivesTheRightWidths) {
  TestSceneSpec spec;
  spec.boxes.push_back(
      BoxOnTable(spec, 0.02f, -0.01f, 0.055f, 0.12f, 0.06f, 2));
  spec.cylinders.push_back(
      {Eigen::Vector3f(-0.1f, 0.02f, 0.74f), 2, 0.03f, 0.06f, 3});
  spec.cylinders.push_back(
      {Eigen::Vector3f(0.0f, 0.12f, 0.77f), 0, 0.03f, 0.08f, 4});
  auto scene = RenderTestScene(spec);
  // 2 mm depth noise along the pixel rays (Kinect v1 at ~0.75 m), seeded.
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 0.002f);
  for (Eigen::Vector3f& p : scene.frame.points)
    p *= (p.z() + noise(rng)) / p.z();
  GraspSelectionStats stats;
  const auto grasps = Select(scene, &stats);
  ASSERT_EQ(grasps.size(), 3u) << stats.message;
  for (const Grasp& g : grasps) {
    const float expected = g.object == 2 ? 0.055f : 0.06f;
    EXPECT_NEAR(g.width_m, expected, 0.005f) << "object " << g.object;
    ExpectWellFormed(g, GraspOptions());
  }
}

TEST(GraspSelectionTest, SameInputSameOutput) {
  TestSceneSpec spec;
  spec.boxes.push_back(BoxOnTable(spec, 0.05f, 0.0f, 0.05f, 0.07f, 0.05f, 2));
  spec.cylinders.push_back(
      {Eigen::Vector3f(-0.08f, 0.0f, 0.76f), 2, 0.03f, 0.04f, 3});
  const auto scene = RenderTestScene(spec);
  GraspSelectionStats s1, s2;
  const auto a = Select(scene, &s1), b = Select(scene, &s2);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), 2u) << s1.message;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].p_g, b[i].p_g);
    EXPECT_EQ(a[i].q_g, b[i].q_g);
    EXPECT_EQ(a[i].object, b[i].object);
  }
  EXPECT_EQ(s1.message, s2.message);
}

}  // namespace
}  // namespace sg
