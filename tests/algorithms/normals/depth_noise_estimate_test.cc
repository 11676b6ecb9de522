#include "algorithms/normals/depth_noise_estimate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "algorithms/normals/organized_normals.h"
#include "datasets/synthetic/test_scenes.h"

namespace sg {
namespace {

// The centre 320 x 240 of a 640 x 480 WRGBD Kinect frame (fx = 570.3 px),
// camera 1.3 m from a box on a box on a table: the depth range (about
// 1.0-1.6 m) and per-pixel geometry of Table 1's generated frames.
synth::TestSceneOptions NoisyFarScene(const synth::SensorModelOptions& sensor,
                                      std::uint64_t seed) {
  synth::TestSceneOptions o;
  o.intrinsics = CameraIntrinsics::Wrgbd();
  o.width = 320, o.height = 240;
  o.intrinsics.cx_px -= 160, o.intrinsics.cy_px -= 120;
  o.camera_distance_m = 1.3;
  o.elevation_rad = 0.61;
  o.sensor_model = sensor;
  o.seed = seed;
  return o;
}

DepthNoiseEstimate EstimateNoiseOf(const Frame& frame,
                                   DepthNoiseOptions options = {}) {
  DepthNoiseEstimate e;
  EXPECT_TRUE(EstimateDepthNoise(frame, options, &e).ok());
  return e;
}

// Axial noise alone (no quantisation), two coefficients: the estimate is
// the coefficient the generator used, and the per-depth bins agree (the
// z^2 model holds by construction).
TEST(DepthNoiseEstimateTest, RecoversTheGeneratorsAxialNoiseCoefficient) {
  for (const double c : {1.425e-3, 0.55e-3}) {
    synth::SensorModelOptions sensor;
    sensor.disparity_quantization = false;
    sensor.axial_noise_coeff_per_m = c;
    const Frame frame = synth::MakeSmallBoxOnBox(NoisyFarScene(sensor, 11));
    DepthNoiseOptions options;
    options.bin_width_m = 0.25f;
    const DepthNoiseEstimate e = EstimateNoiseOf(frame, options);
    ASSERT_TRUE(e.ok) << e.message;
    EXPECT_NEAR(e.axial_noise_per_m, c, 0.05 * c) << e.message;
    EXPECT_GT(e.samples, 40000u);
    // Isotropic noise: both directions read the same.
    EXPECT_NEAR(e.row_noise_per_m, e.column_noise_per_m, 0.06 * c) << e.message;
    EXPECT_GT(e.samples,
              0.98 * e.candidates);  // clipping removes only outliers
    EXPECT_THAT(e.message, ::testing::HasSubstr("axial noise"));
    ASSERT_GE(e.bins.size(), 2u);
    for (const DepthNoiseBin& bin : e.bins) {
      if (bin.samples < 5000) continue;
      EXPECT_NEAR(bin.axial_noise_per_m, c, 0.1 * c) << bin.z_min_m;
    }
  }
}

// The full Kinect model: 1/8 px disparity steps are noise of step / sqrt(12)
// in inverse depth on top of the axial noise, and the estimate is their sum
// of variances (what a normal window's plane fit sees).
TEST(DepthNoiseEstimateTest, CountsDisparityQuantisationAsNoise) {
  const synth::SensorModelOptions sensor;
  const Frame frame = synth::MakeSmallBoxOnBox(NoisyFarScene(sensor, 12));
  const double step_per_m =
      sensor.disparity_step_px / (frame.intrinsics.fx_px * sensor.baseline_m);
  const double c = sensor.axial_noise_coeff_per_m;
  const double expected = std::sqrt(c * c + step_per_m * step_per_m / 12.0);
  const DepthNoiseEstimate e = EstimateNoiseOf(frame);
  ASSERT_TRUE(e.ok) << e.message;
  EXPECT_NEAR(e.axial_noise_per_m, expected, 0.05 * expected) << e.message;
  EXPECT_TRUE(e.bins.empty());  // bins are off by default
}

// Noise shared by neighbours (the generator's correlated option, 0.65 px:
// the real osd-learn table's pixel statistics) reads as its part that
// differs between neighbours: a second difference of a unit field with
// lag correlations rho_1, rho_2 has variance 6 - 8 rho_1 + 2 rho_2, not 6.
TEST(DepthNoiseEstimateTest, CorrelatedNoiseReadsAsItsUncorrelatedPart) {
  synth::SensorModelOptions sensor;
  sensor.disparity_quantization = false;
  sensor.axial_noise_correlation_px = 0.65;
  const Frame frame = synth::MakeSmallBoxOnBox(NoisyFarScene(sensor, 14));
  // The generator's kernel: a Gaussian sampled at -2..2 px.
  double w[5], sum = 0;
  for (int k = -2; k <= 2; ++k)
    sum += w[k + 2] = std::exp(-0.5 * k * k / (0.65 * 0.65));
  auto lag = [&](int d) {
    double s = 0;
    for (int k = 0; k + d < 5; ++k) s += w[k] * w[k + d];
    return s / sum / sum;
  };
  const double rho1 = lag(1) / lag(0), rho2 = lag(2) / lag(0);
  const double c = sensor.axial_noise_coeff_per_m;
  const double expected =
      c * std::sqrt((6 - 8 * rho1 + 2 * rho2) / 6);  // 0.59 c
  const DepthNoiseEstimate e = EstimateNoiseOf(frame);
  ASSERT_TRUE(e.ok) << e.message;
  EXPECT_NEAR(e.axial_noise_per_m, expected, 0.07 * expected) << e.message;
}

// Exact depth: every plane's second differences of 1/z vanish (up to float
// rounding), so the coefficient is about 0 and the noise window stays the
// metric one.
TEST(DepthNoiseEstimateTest, ExactDepthGivesAboutZero) {
  synth::TestSceneOptions o = NoisyFarScene({}, 0);
  o.sensor_model.reset();
  const DepthNoiseEstimate e = EstimateNoiseOf(synth::MakeSmallBoxOnBox(o));
  ASSERT_TRUE(e.ok) << e.message;
  EXPECT_LT(e.axial_noise_per_m, 2e-5);
}

TEST(DepthNoiseEstimateTest, EmptyInvalidAndTinyFramesGiveNoEstimateAndSayWhy) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Frame all_invalid = Frame::Allocate("all_nan", 64, 48);  // NaN points
  Frame tiny = Frame::Allocate("tiny", 2, 2);
  for (auto& p : tiny.points) p = {0.0f, 0.0f, 1.0f};
  Frame empty = Frame::Allocate("empty", 0, 0);
  // Finite z but NaN x: invalid (Frame::IsValidPoint), not measured.
  Frame nan_x = Frame::Allocate("nan_x", 64, 48);
  for (auto& p : nan_x.points) p = {nan, 0.0f, 1.0f};
  for (const Frame* f : {&all_invalid, &tiny, &empty, &nan_x}) {
    const DepthNoiseEstimate e = EstimateNoiseOf(*f);
    EXPECT_FALSE(e.ok) << f->id;
    EXPECT_EQ(e.axial_noise_per_m, 0.0) << f->id;
    EXPECT_THAT(e.message,
                ::testing::HasSubstr("no estimate for frame '" + f->id + "'"));
  }
}

TEST(DepthNoiseEstimateTest, BadOptionsAndInconsistentFramesFail) {
  Frame frame = Frame::Allocate("f", 8, 8);
  DepthNoiseEstimate e;
  DepthNoiseOptions bad;
  bad.clip_sigmas = 1.0f;
  Status s = EstimateDepthNoise(frame, bad, &e);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), ::testing::HasSubstr("clip_sigmas"));
  bad = {}, bad.row_stride = 0;
  EXPECT_THAT(EstimateDepthNoise(frame, bad, &e).message(),
              ::testing::HasSubstr("row_stride"));
  bad = {}, bad.max_depth_change_factor = std::nanf("");
  EXPECT_FALSE(EstimateDepthNoise(frame, bad, &e).ok());
  bad = {}, bad.bin_width_m = -1;
  EXPECT_FALSE(EstimateDepthNoise(frame, bad, &e).ok());
  frame.points.pop_back();
  s = EstimateDepthNoise(frame, {}, &e);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), ::testing::HasSubstr("'f'"));
}

// NormalOptions::estimate_axial_noise: the normals are those of the fixed
// coefficient equal to the frame's estimate (bit for bit), and the image
// records the coefficient used.
TEST(DepthNoiseWindowTest, EstimatedCoefficientDrivesTheNoiseWindow) {
  synth::SensorModelOptions sensor;
  sensor.axial_noise_coeff_per_m = 0.55e-3;  // smooth depth, as Cornell's
  sensor.disparity_quantization = false;
  const Frame frame = synth::MakeSmallBoxOnBox(NoisyFarScene(sensor, 13));
  NormalOptions estimated;
  estimated.target_noise_rad = 0.04f;
  estimated.estimate_axial_noise = true;
  NormalImage a, b, off;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, estimated, &a).ok());
  ASSERT_TRUE(a.noise_estimate.has_value());
  ASSERT_TRUE(a.noise_estimate->ok) << a.noise_estimate->message;
  EXPECT_EQ(a.axial_noise_per_m,
            static_cast<float>(a.noise_estimate->axial_noise_per_m));
  EXPECT_NEAR(a.axial_noise_per_m, 0.55e-3f,
              0.05e-3f);  // not the Kinect's 1.425e-3
  NormalOptions fixed = estimated;
  fixed.estimate_axial_noise = false;
  fixed.axial_noise_per_m = a.axial_noise_per_m;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, fixed, &b).ok());
  EXPECT_FALSE(b.noise_estimate.has_value());
  EXPECT_EQ(b.axial_noise_per_m, fixed.axial_noise_per_m);
  ASSERT_EQ(a.normals.size(), b.normals.size());
  EXPECT_EQ(0, std::memcmp(a.normals.data(), b.normals.data(),
                           a.normals.size() * sizeof(Eigen::Vector3f)));
  // The default (window off) records no coefficient; a reused image is reset.
  ASSERT_TRUE(EstimateOrganizedNormals(frame, {}, &a).ok());
  EXPECT_EQ(a.axial_noise_per_m, 0.0f);
  EXPECT_FALSE(a.noise_estimate.has_value());
}

TEST(DepthNoiseWindowTest,
     FrameWithoutCleanPixelsFallsBackToTheOptionAndSaysSo) {
  NormalOptions o;
  o.target_noise_rad = 0.04f;
  o.estimate_axial_noise = true;
  o.axial_noise_per_m = 0.9e-3f;
  NormalImage normals;
  ASSERT_TRUE(
      EstimateOrganizedNormals(Frame::Allocate("holes", 32, 24), o, &normals)
          .ok());
  ASSERT_TRUE(normals.noise_estimate.has_value());
  EXPECT_FALSE(normals.noise_estimate->ok);
  EXPECT_EQ(normals.axial_noise_per_m, 0.9e-3f);
  EXPECT_THAT(
      normals.noise_estimate->message,
      ::testing::HasSubstr("normals use normals.axial_noise_per_m instead"));
  EXPECT_EQ(normals.CountValid(), 0u);
}

TEST(DepthNoiseWindowTest, EstimateNeedsTheNoiseWindow) {
  NormalOptions o;
  o.estimate_axial_noise = true;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_THAT(why, ::testing::HasSubstr("normals.estimate_axial_noise needs "
                                        "normals.target_noise_rad > 0"));
  o.target_noise_rad = 0.04f;
  EXPECT_TRUE(o.IsValid(&why));
}

}  // namespace
}  // namespace sg
