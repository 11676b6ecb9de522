#include "algorithms/core/frame.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace sg {
namespace {

TEST(FrameTest, AllocateGivesInvalidPixelsOfTheRightSize) {
  const Frame f = Frame::Allocate("f", 4, 3);
  EXPECT_EQ(f.size(), 12u);
  EXPECT_TRUE(f.IsConsistent());
  EXPECT_EQ(f.CountValid(), 0u);
  EXPECT_FALSE(f.IsValid(5));
}

TEST(FrameTest, CountValidCountsFinitePoints) {
  Frame f = Frame::Allocate("f", 2, 2);
  f.points[1] = {0.1f, 0.2f, 1.0f};
  f.points[3] = {0.0f, 0.0f, 0.5f};
  EXPECT_EQ(f.CountValid(), 2u);
  EXPECT_TRUE(f.IsValid(1));
  f.colors.pop_back();
  EXPECT_FALSE(f.IsConsistent());
}

// DESIGN §2: a point with any non-finite coordinate is invalid, not only
// one with a non-finite depth.
TEST(FrameTest, AnyNonFiniteCoordinateMakesThePointInvalid) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  Frame f = Frame::Allocate("f", 3, 2);
  f.points[0] = {nan, 0.0f, 1.0f};
  f.points[1] = {0.0f, inf, 1.0f};
  f.points[2] = {-inf, 0.0f, 1.0f};
  f.points[3] = {0.0f, 0.0f, inf};
  f.points[4] = {0.1f, -0.1f, 0.8f};
  EXPECT_FALSE(f.IsValid(0));
  EXPECT_FALSE(f.IsValid(1));
  EXPECT_FALSE(f.IsValid(2));
  EXPECT_FALSE(f.IsValid(3));
  EXPECT_TRUE(f.IsValid(4));
  EXPECT_FALSE(f.IsValid(5));
  EXPECT_EQ(f.CountValid(), 1u);
  EXPECT_FALSE(Frame::IsValidPoint({0.0f, nan, 2.0f}));
  EXPECT_TRUE(Frame::IsValidPoint({0.0f, 0.0f, -1.0f}));  // finite, if odd
}

TEST(CameraIntrinsicsTest, BackProjectInvertsProject) {
  const CameraIntrinsics k = CameraIntrinsics::Wrgbd();
  const Eigen::Vector3f p = k.BackProject(100.0f, 50.0f, 1.5f);
  EXPECT_FLOAT_EQ(p.z(), 1.5f);
  const Eigen::Vector2f uv = k.Project(p);
  EXPECT_NEAR(uv.x(), 100.0f, 1e-4);
  EXPECT_NEAR(uv.y(), 50.0f, 1e-4);
}

TEST(GraspRectangleTest, AngleIsThatOfTheClosingEdgeModuloPi) {
  GraspRectangle r;
  r.corners_px = {Eigen::Vector2f(10, 10), Eigen::Vector2f(20, 20),
                  Eigen::Vector2f(15, 25), Eigen::Vector2f(5, 15)};
  EXPECT_NEAR(r.AngleRad(), std::numbers::pi_v<float> / 4, 1e-6);
  std::swap(r.corners_px[0], r.corners_px[1]);  // same grasp, reversed
  EXPECT_NEAR(r.AngleRad(), std::numbers::pi_v<float> / 4, 1e-6);
  EXPECT_NEAR(r.OpeningPx(), std::sqrt(200.0f), 1e-4);
  EXPECT_NEAR(r.Center().x(), 12.5f, 1e-6);
}

}  // namespace
}  // namespace sg
