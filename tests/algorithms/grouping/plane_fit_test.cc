#include "algorithms/grouping/plane_fit.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>
#include <vector>

namespace sg {
namespace {

// A tilted plane about 1 m in front of the camera, with noise.
std::vector<Eigen::Vector3f> NoisyPlane(const Eigen::Vector3f& normal,
                                        float offset_m, float sigma_m,
                                        int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uni(-0.3f, 0.3f);
  std::normal_distribution<float> noise(0.0f, sigma_m);
  const Eigen::Vector3f n = normal.normalized();
  const Eigen::Vector3f e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < count; ++i) {
    pts.push_back(-offset_m * n + uni(rng) * e1 + uni(rng) * e2 +
                  noise(rng) * n);
  }
  return pts;
}

// The textbook fit, independent of CGAL: SVD of the centred points M, here
// of the 3 x 3 scatter matrix M^T M (same right singular vectors; a fixed
// size SVD compiles in a fraction of the time of a dynamic-size one).
void EigenFit(const std::vector<Eigen::Vector3f>& pts, Eigen::Vector3d* n,
              double* offset) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : pts) c += p.cast<double>();
  c /= pts.size();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) {
    const Eigen::Vector3d d = p.cast<double>() - c;
    scatter += d * d.transpose();
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(scatter, Eigen::ComputeFullV);
  *n = svd.matrixV().col(2);
  if (n->dot(-c) < 0) *n = -*n;
  *offset = -n->dot(c);
}

TEST(PlaneFitTest, AgreesWithEigenSvdFit) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const auto pts = NoisyPlane(Eigen::Vector3f(0.2f, -0.6f, -1.0f), 1.0f,
                                0.003f, 2000, seed);
    PlaneFit fit;
    ASSERT_TRUE(FitPlane(pts, &fit).ok());
    Eigen::Vector3d n;
    double offset;
    EigenFit(pts, &n, &offset);
    EXPECT_GT(fit.normal.cast<double>().dot(n), 1.0 - 1e-6) << seed;
    EXPECT_NEAR(fit.offset_m, offset, 1e-5) << seed;
    EXPECT_NEAR(fit.rms_m, 0.003f, 0.0003f);
    EXPECT_GT(fit.quality, 0.99f);
    EXPECT_EQ(fit.point_count, pts.size());
  }
}

TEST(PlaneFitTest, ExactPlaneAndOrientationTowardsCamera) {
  // Points on z = 1.2 facing the camera: the normal must be (0, 0, -1).
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) pts.emplace_back(0.01f * i, 0.02f * j, 1.2f);
  }
  PlaneFit fit;
  ASSERT_TRUE(FitPlane(pts, &fit).ok());
  EXPECT_NEAR(fit.normal.z(), -1.0f, 1e-6f);
  EXPECT_NEAR(fit.offset_m, 1.2f, 1e-5f);
  EXPECT_NEAR(fit.rms_m, 0.0f, 1e-6f);
  EXPECT_NEAR(fit.SignedDistance(Eigen::Vector3f(0, 0, 1.0f)), 0.2f, 1e-5f);
  EXPECT_NEAR(fit.quality, 1.0f, 1e-5f);
  EXPECT_NEAR(fit.AsHyperplane().signedDistance(Eigen::Vector3f(0, 0, 1.5f)),
              -0.3f, 1e-5f);
}

TEST(PlaneFitTest, DegenerateInputFails) {
  PlaneFit fit;
  std::vector<Eigen::Vector3f> two = {{0, 0, 1}, {0.1f, 0, 1}};
  EXPECT_EQ(FitPlane(two, &fit).code(), StatusCode::kFailedPrecondition);
  std::vector<Eigen::Vector3f> line;
  for (int i = 0; i < 20; ++i) line.emplace_back(0.01f * i, 0.0f, 1.0f);
  EXPECT_EQ(FitPlane(line, &fit).code(), StatusCode::kFailedPrecondition);
  std::vector<Eigen::Vector3f> same(5, Eigen::Vector3f(0, 0, 1));
  EXPECT_EQ(FitPlane(same, &fit).code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ(FitPlane({}, &fit).code(), StatusCode::kFailedPrecondition);
}

}  // namespace
}  // namespace sg
