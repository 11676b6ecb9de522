#include "datasets/synthetic/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "datasets/synthetic/renderer.h"
#include "datasets/synthetic/test_scenes.h"
#include "tests/datasets/synthetic/frame_bytes.h"

namespace sg::synth {
namespace {

SensorModelOptions OnlyNoise() {
  SensorModelOptions o;
  o.disparity_quantization = false;
  o.projector_shadows = false;
  o.dropout_probability = 0;
  o.max_incidence_rad = std::numbers::pi / 2;
  return o;
}

// A bare table seen straight down from `distance_m`: every pixel at that z.
Frame FlatTable(double distance_m) {
  TestSceneOptions o;
  o.elevation_rad = std::numbers::pi / 2;
  o.camera_distance_m = distance_m;
  Scene s = BoxOnTableScene(BoxView::kFaceOn, o);
  s.objects.clear();
  s.table = TablePrimitive({8, 8}, {0.0, 0.0}, {});
  Frame f;
  EXPECT_TRUE(RenderScene(s, &f).ok());
  return f;
}

double DepthStd(const Frame& f, double z0) {
  double sum_sq = 0;
  int n = 0;
  for (const auto& p : f.points) {
    if (!std::isfinite(p.z())) continue;
    sum_sq += (p.z() - z0) * (p.z() - z0);
    ++n;
  }
  return std::sqrt(sum_sq / n);
}

TEST(SensorModelTest, AxialNoiseStdFollowsQuadraticModel) {
  for (double z : {1.0, 2.0}) {
    Frame f = FlatTable(z);
    ASSERT_TRUE(ApplySensorModel(OnlyNoise(), 11, &f).ok());
    const double expected = 1.425e-3 * z * z;
    EXPECT_NEAR(DepthStd(f, z), expected, 0.1 * expected) << "z = " << z;
    EXPECT_EQ(f.CountValid(), f.size());
  }
}

// std of the horizontal depth difference of adjacent pixels over the depth
// std: sqrt(2) for iid noise, sqrt(2 (1 - rho)) for neighbour correlation
// rho (about 0.55 at 0.65 px, so about 0.95).
double AdjacentDifferenceRatio(const Frame& f, double z0) {
  double sum_sq = 0;
  int n = 0;
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u + 1 < f.width; ++u) {
      const double a = f.points[v * f.width + u].z();
      const double b = f.points[v * f.width + u + 1].z();
      if (!std::isfinite(a) || !std::isfinite(b)) continue;
      sum_sq += (a - b) * (a - b);
      ++n;
    }
  }
  return std::sqrt(sum_sq / n) / DepthStd(f, z0);
}

// The Kinect's block-matching disparity makes neighbours share their error:
// correlated noise keeps the per-pixel std but not the iid pixel-to-pixel
// differences; the default (0) is iid noise per pixel.
TEST(SensorModelTest, AxialNoiseCanBeSpatiallyCorrelated) {
  SensorModelOptions o = OnlyNoise();
  o.axial_noise_correlation_px = 0.65;
  Frame correlated = FlatTable(1.5);
  ASSERT_TRUE(ApplySensorModel(o, 3, &correlated).ok());
  EXPECT_NEAR(AdjacentDifferenceRatio(correlated, 1.5), 0.95, 0.1);
  const double expected = 1.425e-3 * 1.5 * 1.5;
  EXPECT_NEAR(DepthStd(correlated, 1.5), expected, 0.1 * expected);
  SensorModelOptions iid = OnlyNoise();
  Frame independent = FlatTable(1.5);
  ASSERT_TRUE(ApplySensorModel(iid, 3, &independent).ok());
  EXPECT_NEAR(AdjacentDifferenceRatio(independent, 1.5), std::sqrt(2.0), 0.05);
  EXPECT_NEAR(DepthStd(independent, 1.5), expected, 0.1 * expected);
}

TEST(SensorModelTest, DisparityIsQuantisedToEighthPixels) {
  Frame f = FlatTable(1.3);
  SensorModelOptions o = OnlyNoise();
  o.disparity_quantization = true;
  ASSERT_TRUE(ApplySensorModel(o, 3, &f).ok());
  const double fb = f.intrinsics.fx_px * 0.075;
  for (std::size_t i = 0; i < f.size(); i += 97) {
    const double eighths = fb / f.points[i].z() * 8;
    ASSERT_NEAR(eighths, std::round(eighths), 1e-3) << "pixel " << i;
    // Points stay on their pixel's ray.
    const Eigen::Vector3f p = f.intrinsics.BackProject(
        static_cast<float>(i % f.width), static_cast<float>(i / f.width),
        f.points[i].z());
    ASSERT_NEAR((p - f.points[i]).norm(), 0, 1e-5);
  }
}

TEST(SensorModelTest, ShadowsFallLeftOfTheBoxOnly) {
  TestSceneOptions top;
  top.elevation_rad = std::numbers::pi / 2;
  const Frame exact = MakeBoxOnTable(BoxView::kFaceOn, top);
  Frame f = exact;
  SensorModelOptions o = OnlyNoise();
  o.axial_noise = false;
  o.projector_shadows = true;
  ASSERT_TRUE(ApplySensorModel(o, 0, &f).ok());
  const int v = 240;
  int u_min = f.width, u_max = -1;
  for (int u = 0; u < f.width; ++u) {
    if (exact.ground_truth.object_labels->at(u, v) == ObjectLabel(0)) {
      u_min = std::min(u_min, u), u_max = std::max(u_max, u);
    }
  }
  ASSERT_LT(u_min, u_max);
  auto valid = [&](int u) {
    return f.IsValid(static_cast<std::size_t>(v) * f.width + u);
  };
  // Disparity step at the edge: f b (1/0.88 - 1/1.0) = 5.4 px of shadow.
  for (int u = u_min - 5; u < u_min; ++u) EXPECT_FALSE(valid(u)) << u;
  EXPECT_TRUE(valid(u_min - 7));
  for (int u = u_min; u <= u_max + 10; ++u) EXPECT_TRUE(valid(u)) << u;
  EXPECT_EQ(f.ground_truth.object_labels->at(u_min - 2, v), kUnlabeled);
  EXPECT_FALSE(std::isnan(f.ground_truth.depths_m[v * f.width + u_min - 2]));
}

TEST(SensorModelTest, DropoutsMatchTheirProbability) {
  Frame f = FlatTable(1.0);
  SensorModelOptions o = OnlyNoise();
  o.axial_noise = false;
  o.dropout_probability = 0.05;
  ASSERT_TRUE(ApplySensorModel(o, 5, &f).ok());
  const double dropped = 1.0 - static_cast<double>(f.CountValid()) / f.size();
  EXPECT_NEAR(dropped, 0.05, 0.005);
}

TEST(SensorModelTest, OffLeavesTheFrameUntouchedAndSeedsRepeat) {
  const Frame exact = MakeCylinderOnTable();
  Frame off = exact;
  ASSERT_TRUE(ApplySensorModel(SensorModelOptions::Off(), 1, &off).ok());
  EXPECT_EQ(testing::FrameBytes(off), testing::FrameBytes(exact));
  Frame a = exact, b = exact, c = exact;
  ASSERT_TRUE(ApplySensorModel({}, 1, &a).ok());
  ASSERT_TRUE(ApplySensorModel({}, 1, &b).ok());
  ASSERT_TRUE(ApplySensorModel({}, 2, &c).ok());
  EXPECT_EQ(testing::FrameBytes(a), testing::FrameBytes(b));
  EXPECT_NE(testing::FrameBytes(a), testing::FrameBytes(c));
  EXPECT_NE(testing::FrameBytes(a), testing::FrameBytes(exact));
}

TEST(SensorModelTest, InvalidOptionsAreRejectedWithAReason) {
  std::string why;
  EXPECT_TRUE(SensorModelOptions{}.IsValid(&why));
  auto expect_invalid = [](SensorModelOptions o, const std::string& field) {
    std::string why;
    EXPECT_FALSE(o.IsValid(&why));
    EXPECT_NE(why.find(field), std::string::npos) << why;
    Frame f = MakeCylinderOnTable();
    const Status st = ApplySensorModel(o, 0, &f);
    EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  };
  SensorModelOptions o;
  o.dropout_probability = 1.0;
  expect_invalid(o, "dropout_probability");
  o = {};
  o.baseline_m = 0;
  expect_invalid(o, "baseline_m");
  o = {};
  o.disparity_step_px = -1;
  expect_invalid(o, "disparity_step_px");
  o = {};
  o.axial_noise_coeff_per_m = std::nan("");
  expect_invalid(o, "axial_noise_coeff_per_m");
  o = {};
  o.max_incidence_rad = 2;
  expect_invalid(o, "max_incidence_rad");
  o = {};
  o.axial_noise_correlation_px = -1;
  expect_invalid(o, "axial_noise_correlation_px");
  o = {};
  o.max_depth_m = 0.1;
  expect_invalid(o, "max_depth_m");
}

TEST(SensorModelTest, InconsistentFrameIsAnError) {
  Frame f = MakeCylinderOnTable();
  f.colors.pop_back();
  EXPECT_EQ(ApplySensorModel({}, 0, &f).code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace sg::synth
