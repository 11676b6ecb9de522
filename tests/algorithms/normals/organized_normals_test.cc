#include "algorithms/normals/organized_normals.h"

#include <gmock/gmock.h>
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

// NormalOptions::target_noise_rad: on a plane at 1.4 m with the Kinect's
// axial noise there (1.425e-3 z^2 = 2.8 mm), the metric 5 mm window has a
// half-size of 2 px and a predicted tilt noise of 0.15 rad per axis (0.2
// measured: the covariance normal also absorbs the noise along the
// normal); the noise-adaptive window (half-size 4 px for a target of
// 0.04 rad) predicts 0.045 rad per axis (0.051 measured), so an RMS angle
// of about sqrt(2) * 0.05 rad over the two axes. Principal point at the
// image centre: off-axis, noise along the rays adds a tilt bias.
TEST(OrganizedNormalsTest, NoiseAdaptiveWindowMeetsItsTargetOnAFarNoisyPlane) {
  const Eigen::Vector3f n(0.0f, 0.0f, -1.0f);
  Scene scene;
  scene.planes.push_back({{0, 0, 1.4f}, n, 1, {100, 100, 100}});
  const Frame frame = RenderScene(scene, 160, 120, 1.425e-3f * 1.4f * 1.4f, 7,
                                  {525.0f, 525.0f, 79.5f, 59.5f});
  auto rms_angle_rad = [&](float target_noise_rad) {
    NormalOptions options;
    options.target_noise_rad = target_noise_rad;
    NormalImage normals;
    EXPECT_TRUE(EstimateOrganizedNormals(frame, options, &normals).ok());
    double sum = 0;
    int count = 0;
    for (int v = 10; v < 110; ++v) {
      for (int u = 10; u < 150; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * 160 + u;
        if (!normals.IsValid(i)) continue;
        const double a = AngleDeg(normals.normals[i], n) * 3.14159265 / 180;
        sum += a * a, ++count;
      }
    }
    EXPECT_GT(count, 13000);
    return std::sqrt(sum / count);
  };
  const double metric = rms_angle_rad(0.0f), adaptive = rms_angle_rad(0.04f);
  EXPECT_GT(metric, std::sqrt(2.0) * 0.15);
  EXPECT_LT(adaptive, 1.25 * std::sqrt(2.0) * 0.05);
  EXPECT_GT(adaptive, 0.8 * std::sqrt(2.0) * 0.045);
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
  // The noise-adaptive window: target in [0, 1] (0 = off), noise > 0.
  NormalOptions noise;
  noise.target_noise_rad = 0.04f;
  EXPECT_TRUE(noise.IsValid(nullptr));
  for (const float target : {-0.01f, 1.5f, std::numeric_limits<float>::quiet_NaN()}) {
    noise.target_noise_rad = target;
    EXPECT_FALSE(noise.IsValid(&why)) << target;
    EXPECT_THAT(why, ::testing::HasSubstr("normals.target_noise_rad")) << target;
  }
  noise.target_noise_rad = 0.04f;
  for (const float per_m : {0.0f, -1e-3f, std::numeric_limits<float>::quiet_NaN()}) {
    noise.axial_noise_per_m = per_m;
    EXPECT_FALSE(noise.IsValid(&why)) << per_m;
    EXPECT_THAT(why, ::testing::HasSubstr("normals.axial_noise_per_m")) << per_m;
  }
  EXPECT_EQ(EstimateOrganizedNormals(Frame::Allocate("g", 8, 8), noise, &normals).code(),
            StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace sg
