#include "algorithms/grouping/surfel_stats.h"

#include <gtest/gtest.h>

#include "algorithms/surfels/surfel_builder.h"
#include "tests/algorithms/grouping/synthetic_scene.h"

namespace sg {
namespace {

testing::RenderedScene BoxOnTable() {
  testing::SceneBuilder b(Eigen::Vector3f(0.0f, -0.75f, 0.65f),
                          Eigen::Vector3f(0.0f, 0.0f, 0.05f));
  b.AddRectangle(0.0f, -0.6f, 0.6f, -0.35f, 0.6f);
  b.AddBox({0.0f, 0.05f, 0.06f}, {0.16f, 0.10f, 0.12f}, 0.5f);
  return b.Render(0.0f);
}

TEST(SurfelStatsTest, FillsGeometryOfEverySurfel) {
  const testing::RenderedScene s = BoxOnTable();
  ASSERT_EQ(s.surfels.size(),
            static_cast<std::size_t>(s.surfel_labels.MaxLabel()));
  for (std::size_t k = 0; k < s.surfels.size(); ++k) {
    const Surfel& sf = s.surfels[k];
    EXPECT_EQ(sf.id, k + 1);
    for (std::uint32_t i : sf.pixels) EXPECT_EQ(s.surfel_labels[i], sf.id);
    for (std::uint32_t i : sf.boundary) EXPECT_EQ(s.surfel_labels[i], sf.id);
    // BuildSurfels' boundary (IsSurfelBoundaryPixel), the frame border
    // included; every labelled pixel of the surfel is looked at.
    std::size_t on_boundary = 0;
    for (int v = 0; v < s.surfel_labels.height(); ++v) {
      for (int u = 0; u < s.surfel_labels.width(); ++u) {
        if (s.surfel_labels.at(u, v) == sf.id)
          on_boundary += IsSurfelBoundaryPixel(s.surfel_labels, u, v);
      }
    }
    EXPECT_EQ(sf.boundary.size(), on_boundary);
    EXPECT_LE(sf.boundary.size(), sf.pixels.size());
    // Facing the camera, and through the centroid.
    EXPECT_LT(sf.mean_normal.dot(sf.centroid_m), 0.0f);
    EXPECT_NEAR(sf.plane.signedDistance(sf.centroid_m), 0.0f, 1e-4f);
  }
  // The table (first pixel of the image bottom is table): its plane is the
  // world plane z = 0, so every table pixel lies on it.
  const Label table = s.SurfelsOf(1, 0).front();
  const Surfel& t = s.surfels[table - 1];
  for (std::uint32_t i : t.pixels) {
    EXPECT_NEAR(t.plane.signedDistance(s.frame.points[i]), 0.0f, 1e-4f);
  }
  EXPECT_GT(t.mean_lab.x(), 0.0f);  // a grey-blue colour has lightness > 0
  EXPECT_EQ(t.mean_beta_rad, 0.0f);
}

TEST(SurfelStatsTest, MeanNormalFromGivenNormals) {
  const testing::RenderedScene s = BoxOnTable();
  // All normals pointing away from the camera: flipped back towards it.
  std::vector<Eigen::Vector3f> normals(s.frame.size(),
                                       Eigen::Vector3f(0, 0, 1));
  std::vector<Surfel> surfels;
  ASSERT_TRUE(
      ComputeSurfelStats(s.frame, s.surfel_labels, &normals, &surfels).ok());
  for (const Surfel& sf : surfels) {
    EXPECT_NEAR(sf.mean_normal.z(), -1.0f, 1e-5f);
  }
  normals.pop_back();
  EXPECT_EQ(
      ComputeSurfelStats(s.frame, s.surfel_labels, &normals, &surfels).code(),
      StatusCode::kInvalidArgument);
  EXPECT_EQ(
      ComputeSurfelStats(s.frame, LabelImage(3, 3), nullptr, &surfels).code(),
      StatusCode::kInvalidArgument);
}

TEST(SurfelStatsTest, GatherCapsPointsAndChecksIds) {
  const testing::RenderedScene s = BoxOnTable();
  std::vector<SurfelGeometry> g;
  ASSERT_TRUE(
      GatherSurfelGeometry(s.frame, s.surfel_labels, s.surfels, 500, &g).ok());
  ASSERT_EQ(g.size(), s.surfels.size());
  for (std::size_t k = 0; k < g.size(); ++k) {
    EXPECT_EQ(g[k].id, s.surfels[k].id);
    EXPECT_EQ(g[k].valid_point_count, s.surfels[k].pixels.size());
    if (g[k].valid_point_count > 500) {
      EXPECT_LE(g[k].points_m.size(), 500u);
      EXPECT_GE(g[k].points_m.size(), 250u);  // an even stride of at most 2x
    } else {
      EXPECT_EQ(g[k].points_m.size(), g[k].valid_point_count);
    }
    if (g[k].has_plane) {
      EXPECT_NEAR(g[k].SignedDistance(g[k].centroid_m), 0.0f, 1e-5f);
      EXPECT_LT(g[k].normal.dot(g[k].centroid_m), 0.0f);
    }
  }
  std::vector<Surfel> twice = s.surfels;
  twice.push_back(twice.front());
  EXPECT_EQ(GatherSurfelGeometry(s.frame, s.surfel_labels, twice, 0, &g).code(),
            StatusCode::kInvalidArgument);
  std::vector<Surfel> missing(s.surfels.begin() + 1, s.surfels.end());
  EXPECT_EQ(
      GatherSurfelGeometry(s.frame, s.surfel_labels, missing, 0, &g).code(),
      StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace sg
