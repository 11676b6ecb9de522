#include "algorithms/normals/organized_normals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/support/analytic_scene.h"

namespace sg {
namespace {

using testing::RenderScene;
using testing::Scene;
using testing::ScenePlane;

float AngleDeg(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0f, 1.0f)) *
         180.0f / 3.14159265f;
}

TEST(OrganizedNormalsTest, SlantedPlaneGivesItsNormalTowardsTheCamera) {
  const Eigen::Vector3f n = Eigen::Vector3f(0.3f, -0.6f, -1.0f).normalized();
  Scene scene;
  scene.planes.push_back({{0, 0, 1.2f}, n, 1, {100, 100, 100}});
  const Frame frame = RenderScene(scene, 160, 120, 0.0005f);
  NormalImage normals;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, {}, &normals).ok());
  ASSERT_EQ(normals.normals.size(), frame.size());
  int checked = 0;
  double sum_err = 0;
  for (int v = 10; v < 110; ++v) {
    for (int u = 10; u < 150; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * 160 + u;
      ASSERT_TRUE(normals.IsValid(i));
      EXPECT_LT(normals.normals[i].dot(frame.points[i]), 0.0f);
      EXPECT_NEAR(normals.normals[i].norm(), 1.0f, 1e-4f);
      const float err = AngleDeg(normals.normals[i], n);
      EXPECT_LT(err, 8.0f) << u << "," << v;  // 5x5 window, 0.5 mm noise
      sum_err += err;
      ++checked;
    }
  }
  EXPECT_GT(checked, 10000);
  EXPECT_LT(sum_err / checked, 1.5);
}

TEST(OrganizedNormalsTest, NoiseFreePlaneIsExact) {
  const Eigen::Vector3f n = Eigen::Vector3f(-0.2f, 0.1f, -1.0f).normalized();
  Scene scene;
  scene.planes.push_back({{0, 0, 0.8f}, n, 1, {100, 100, 100}});
  const Frame frame = RenderScene(scene, 64, 48);
  NormalImage normals;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, {}, &normals).ok());
  for (std::size_t i = 0; i < frame.size(); ++i) {
    ASSERT_TRUE(normals.IsValid(i));
    EXPECT_LT(AngleDeg(normals.normals[i], n), 0.1f);
    EXPECT_LT(normals.curvature[i], 1e-4f);
  }
}

// Two fronto-parallel planes with a 10 cm step: a window straddling the
// step would tilt the normals next to it; the edge-aware window must not.
TEST(OrganizedNormalsTest, DoesNotSmoothAcrossDepthDiscontinuities) {
  Frame frame = Frame::Allocate("step", 80, 60);
  for (int v = 0; v < 60; ++v) {
    for (int u = 0; u < 80; ++u) {
      const float z = u < 40 ? 1.0f : 1.1f;
      frame.points[static_cast<std::size_t>(v) * 80 + u] =
          frame.intrinsics.BackProject(static_cast<float>(u), static_cast<float>(v), z);
    }
  }
  NormalImage normals;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, {}, &normals).ok());
  for (int v = 5; v < 55; ++v) {
    for (int u = 30; u < 50; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * 80 + u;
      ASSERT_TRUE(normals.IsValid(i)) << u << "," << v;
      EXPECT_LT(AngleDeg(normals.normals[i], {0, 0, -1}), 0.5f) << u << "," << v;
    }
  }
}

TEST(OrganizedNormalsTest, SparseAndInvalidPixelsHaveNaNNormals) {
  Frame frame = Frame::Allocate("sparse", 40, 40);
  for (int v = 0; v < 40; v += 5) {
    for (int u = 0; u < 40; u += 5) {
      frame.points[static_cast<std::size_t>(v) * 40 + u] =
          frame.intrinsics.BackProject(static_cast<float>(u), static_cast<float>(v), 1.0f);
    }
  }
  NormalImage normals;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, {}, &normals).ok());
  EXPECT_EQ(normals.CountValid(), 0u);
  EXPECT_TRUE(std::isnan(normals.curvature[1]));
}

// A point with a NaN x (or infinite y) beside a finite depth is invalid
// (Frame::IsValid): it gets no normal, and it must not poison the integral
// images, so that every other pixel of the plane keeps its exact normal.
TEST(OrganizedNormalsTest, NonFiniteXOrYIsAnInvalidPixelNotAPoisonedWindow) {
  const Eigen::Vector3f n = Eigen::Vector3f(-0.2f, 0.1f, -1.0f).normalized();
  Scene scene;
  scene.planes.push_back({{0, 0, 0.8f}, n, 1, {100, 100, 100}});
  Frame frame = RenderScene(scene, 64, 48);
  const std::size_t bad_x = 20 * 64 + 10, bad_y = 30 * 64 + 40;
  frame.points[bad_x].x() = std::numeric_limits<float>::quiet_NaN();
  frame.points[bad_y].y() = std::numeric_limits<float>::infinity();
  NormalImage normals;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, {}, &normals).ok());
  EXPECT_FALSE(normals.IsValid(bad_x));
  EXPECT_FALSE(normals.IsValid(bad_y));
  EXPECT_EQ(normals.CountValid(), frame.size() - 2);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (i == bad_x || i == bad_y) continue;
    ASSERT_TRUE(normals.IsValid(i)) << i;
    EXPECT_LT(AngleDeg(normals.normals[i], n), 0.1f) << i;
  }
}

TEST(OrganizedNormalsTest, RejectsBadOptionsAndInconsistentFrames) {
  Frame frame = Frame::Allocate("f", 8, 8);
  NormalImage normals;
  NormalOptions bad;
  bad.max_half_window_px = 0;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_FALSE(why.empty());
  EXPECT_EQ(EstimateOrganizedNormals(frame, bad, &normals).code(),
            StatusCode::kInvalidArgument);
  frame.colors.pop_back();
  EXPECT_EQ(EstimateOrganizedNormals(frame, {}, &normals).code(),
            StatusCode::kInvalidArgument);
  EXPECT_TRUE(NormalOptions{}.IsValid(nullptr));
}

}  // namespace
}  // namespace sg
