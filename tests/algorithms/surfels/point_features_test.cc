#include "algorithms/surfels/point_features.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <string>

#include "algorithms/surfels/surfel_options.h"
#include "datasets/pcd_io.h"
#include "datasets/synthetic/test_scenes.h"
#include "tests/support/analytic_scene.h"
#include "tests/support/test_data.h"
#include "tests/support/test_scene_options.h"

namespace sg {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

Frame FrontoParallelPlane(int w, int h, float z) {
  Frame f = Frame::Allocate("plane", w, h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      f.points[static_cast<std::size_t>(v) * w + u] =
          f.intrinsics.BackProject(static_cast<float>(u), static_cast<float>(v), z);
  return f;
}

TEST(PointFeaturesTest, PlaneHasZeroBetaAndGammaOfTheViewingRay) {
  const Frame frame = FrontoParallelPlane(64, 48, 1.0f);
  NormalImage normals;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, {}, &normals).ok());
  PointFeatures f;
  ASSERT_TRUE(ComputePointFeatures(frame, normals, 5, &f).ok());
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * 64 + u;
      ASSERT_TRUE(f.valid[i]);
      EXPECT_NEAR(f.beta_rad[i], 0.0f, 2e-3f);
      // n = (0, 0, -1); v_c = p: gamma = pi - angle between p and the axis.
      const Eigen::Vector3f& p = frame.points[i];
      const float expected = kPi - std::acos(p.z() / p.norm());
      EXPECT_NEAR(f.gamma_rad[i], expected, 2e-3f);
    }
  }
}

// Two planes meeting at 90 degrees: beta (Eq. 3) peaks on the crease and is
// ~0 away from it; the peak is below 90 degrees because it is a mean.
TEST(PointFeaturesTest, BetaPeaksAtACrease) {
  const testing::TableView view;
  testing::Scene scene;
  scene.planes.push_back(testing::Table(view));
  scene.boxes.push_back(testing::BoxOnTable(view, {0.4f, 0.3f, 0.3f}, {0, 0}, 0.0f));
  const Frame frame = testing::RenderScene(scene, 320, 240, 0.0f,
                                           7, {262.5f, 262.5f, 159.5f, 119.5f});
  NormalImage normals;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, {}, &normals).ok());
  PointFeatures f;
  ASSERT_TRUE(ComputePointFeatures(frame, normals, 5, &f).ok());
  const LabelImage& gt = *frame.ground_truth.patch_labels;
  // Column through the middle: find the front-face / top-face transition.
  float max_beta = 0, far_beta = 0;
  for (int v = 1; v < 240; ++v) {
    const std::size_t i = static_cast<std::size_t>(v) * 320 + 160;
    if (gt[i] != gt[i - 320] && gt[i] >= 10 && gt[i - 320] >= 10) {
      for (int dv = -3; dv <= 3; ++dv) max_beta = std::max(max_beta, f.beta_rad[i + dv * 320]);
      far_beta = f.beta_rad[i + 12 * 320];
    }
  }
  EXPECT_GT(max_beta, 0.2f);
  EXPECT_LT(far_beta, 0.01f);
}

TEST(PointFeaturesTest, LabOfKnownColours) {
  Frame frame = FrontoParallelPlane(3, 1, 1.0f);
  frame.colors = {{255, 255, 255}, {255, 0, 0}, {0, 0, 0}};
  std::vector<Eigen::Vector3f> lab;
  ComputeLab(frame, &lab);
  EXPECT_NEAR(lab[0].x(), 100.0f, 0.5f);
  EXPECT_NEAR(lab[0].y(), 0.0f, 1.0f);
  EXPECT_NEAR(lab[0].z(), 0.0f, 1.0f);
  // sRGB red, D65: L* 53.24, a* 80.09, b* 67.20.
  EXPECT_NEAR(lab[1].x(), 53.24f, 0.6f);
  EXPECT_NEAR(lab[1].y(), 80.09f, 1.5f);
  EXPECT_NEAR(lab[1].z(), 67.20f, 1.5f);
  EXPECT_NEAR(lab[2].x(), 0.0f, 0.5f);
}

TEST(PointFeaturesTest, InvalidPixelsAreNaNAndBadInputFails) {
  Frame frame = FrontoParallelPlane(32, 32, 1.0f);
  frame.points[5].setConstant(std::numeric_limits<float>::quiet_NaN());
  NormalImage normals;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, {}, &normals).ok());
  PointFeatures f;
  ASSERT_TRUE(ComputePointFeatures(frame, normals, 3, &f).ok());
  EXPECT_FALSE(f.valid[5]);
  EXPECT_TRUE(std::isnan(f.beta_rad[5]));
  EXPECT_TRUE(std::isnan(f.gamma_rad[5]));
  EXPECT_TRUE(std::isnan(f.lab[5].x()));
  EXPECT_TRUE(f.valid[6]);
  EXPECT_EQ(ComputePointFeatures(frame, normals, 4, &f).code(), StatusCode::kInvalidArgument);
  normals.width = 31;
  EXPECT_EQ(ComputePointFeatures(frame, normals, 5, &f).code(), StatusCode::kInvalidArgument);
}

// Eq. 3 written plainly, per pixel, in double with std::acos: the mean
// angle to the valid normals of the sigma x sigma window (centre excluded,
// clipped at the image border), 0 without one, NaN at an invalid pixel.
// Rows with v % row_step == 0 are checked (every ring slot of the kernel's
// sums is among them for any step not a multiple of sigma / 2 + 1).
void ExpectBetaAsPlainEq3(const Frame& frame, const std::string& name, int row_step,
                          int sigma_px = SurfelOptions().sigma_px) {
  const SurfelOptions o;
  NormalImage normals;
  PointFeatures f;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, o.normals, &normals).ok()) << name;
  ASSERT_TRUE(ComputePointFeatures(frame, normals, sigma_px, &f).ok()) << name;
  const int w = frame.width, h = frame.height, r = sigma_px / 2;
  auto valid = [&](std::size_t i) { return frame.IsValidPoint(frame.points[i]) && normals.IsValid(i); };
  double max_error = 0;
  std::size_t checked = 0;
  for (int v = 0; v < h; v += row_step) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      if (!valid(i)) {
        ASSERT_TRUE(std::isnan(f.beta_rad[i])) << name << " pixel " << i;
        continue;
      }
      double sum = 0;
      int count = 0;
      for (int vv = std::max(0, v - r); vv <= std::min(h - 1, v + r); ++vv) {
        for (int uu = std::max(0, u - r); uu <= std::min(w - 1, u + r); ++uu) {
          const std::size_t j = static_cast<std::size_t>(vv) * w + uu;
          if (j == i || !valid(j)) continue;
          const double d = normals.normals[i].cast<double>().dot(normals.normals[j].cast<double>());
          sum += std::acos(std::clamp(d, -1.0, 1.0)), ++count;
        }
      }
      const double expected = count > 0 ? sum / count : 0.0;
      max_error = std::max(max_error, std::abs(expected - f.beta_rad[i]));
      ++checked;
    }
  }
  EXPECT_GT(checked * row_step, frame.size() / 4) << name;
  // fast_angles.h's acos is within 6.8e-5 rad of std::acos, but the kernel's
  // cosine is a float dot product: near 1, where acos is steepest, its
  // rounding (~6e-8) moves the angle by up to ~3.5e-4 rad.
  EXPECT_LT(max_error, 5e-4) << name;
}

TEST(PointFeaturesTest, BetaEqualsAPlainEq3OnRealAndGeneratedFrames) {
  const synth::TestSceneOptions noisy = testing::NoisyKinectCentre(5);
  ExpectBetaAsPlainEq3(synth::MakeSmallBoxOnBox(noisy), "generated small box on box", 1);
  // sigma 5 (radius 2) has its own kernels; other windows the general loop.
  ExpectBetaAsPlainEq3(synth::MakeSmallBoxOnBox(noisy), "generated, sigma 3", 3, 3);
  ExpectBetaAsPlainEq3(synth::MakeSmallBoxOnBox(noisy), "generated, sigma 7", 3, 7);
  SG_REQUIRE_SHARED_DATA(data);
  Frame frame;
  ASSERT_TRUE(ReadPcd((data / "osd-learn" / "learn0.pcd").string(), &frame).ok());
  ExpectBetaAsPlainEq3(frame, "learn0", 4);
}

// The kernels run over each row's valid ranges only (runs closer than 16
// pixels merged): holes of every width around that, at the row ends and
// single valid pixels between them, must not change beta (a skipped pair
// would move it by ~angle / 24) nor the Lab of any valid pixel (bit for bit
// the unmasked conversion), and leave invalid pixels NaN.
TEST(PointFeaturesTest, HolesOfEveryWidthKeepBetaAndLab) {
  Frame frame = synth::MakeSmallBoxOnBox(testing::NoisyKinectCentre(5));
  const int w = frame.width, h = frame.height;
  for (int v = 0; v < h; ++v) {
    int u = (v % 3 == 0) ? 0 : v % 7;  // some rows start with a hole
    for (int hole = 1; u < w; ++hole) {
      const int width = 1 + (hole * 5 + v) % 21;  // 1 .. 21 pixels
      for (int k = 0; k < width && u + k < w; ++k) {
        frame.points[static_cast<std::size_t>(v) * w + u + k].setConstant(
            std::numeric_limits<float>::quiet_NaN());
      }
      u += width + 1 + (hole * 3 + v) % 19;  // valid runs of 1 .. 19 pixels
    }
  }
  ExpectBetaAsPlainEq3(frame, "holes", 1);
  NormalImage normals;
  PointFeatures f;
  ASSERT_TRUE(
      EstimateOrganizedNormals(frame, SurfelOptions().normals, &normals).ok());
  ASSERT_TRUE(
      ComputePointFeatures(frame, normals, SurfelOptions().sigma_px, &f).ok());
  std::vector<Eigen::Vector3f> all;
  ComputeLab(frame, &all);
  std::size_t valid = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!f.valid[i]) {
      ASSERT_TRUE(std::isnan(f.lab[i].x()) && std::isnan(f.lab[i].z())) << i;
      continue;
    }
    ++valid;
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(std::bit_cast<std::uint32_t>(f.lab[i][c]),
                std::bit_cast<std::uint32_t>(all[i][c]))
          << i;
    }
  }
  EXPECT_GT(valid, frame.size() / 4);
  EXPECT_LT(valid, frame.size() * 3 / 4);
}

}  // namespace
}  // namespace sg
