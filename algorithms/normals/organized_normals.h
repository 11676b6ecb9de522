// Organized surface-normal estimation (Sec. 3.1 input): per-pixel normals of
// an organized cloud from the covariance of a square pixel window, computed
// with integral images of x, y, z and their outer products, so the cost per
// pixel is constant whatever the window size.
//
// The window half-size is depth dependent (a fixed metric support radius
// projected into the image) and is shrunk so that it never reaches a depth
// discontinuity: normals do not smooth across object edges. Pixels next to a
// discontinuity take the normal of the adjacent pixel on their own side.
// Normals point towards the camera (dot(n, p) < 0). A pixel gets a NaN normal
// when its point is invalid or its neighbourhood has too few valid points.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/core/frame.h"
#include "algorithms/core/status.h"
#include "algorithms/normals/depth_noise_estimate.h"

namespace sg {

struct NormalOptions {
  // Metric support radius of the covariance window (m). The window half-size
  // in pixels is round(support_radius_m * fx / z), clamped to
  // [min_half_window_px, max_half_window_px] (depth-dependent smoothing).
  float support_radius_m = 0.005f;
  int min_half_window_px = 1;  // smallest half-size (3x3 window)
  int max_half_window_px = 6;  // largest half-size (13x13 window)
  // Noise-adaptive window (not in the paper, which does not say how normals
  // are estimated; paper/method_notes.md "Far range: the noise-adaptive
  // normal window"). When > 0, the half-size is at least
  //   k_noise(z) = sqrt(sqrt(3) * axial_noise_per_m * fx * z / (2 * target_noise_rad)) - 1/2,
  // the half-size at which the least-squares plane of a (2k + 1)^2 window
  // with iid axial noise sigma_z = axial_noise_per_m * z^2 at pixel spacing
  // z / fx has a tilt standard deviation of target_noise_rad
  // (sqrt(3) sigma_z / (s (2k + 1) sqrt(k (k + 1))) ~ sqrt(3) sigma_z / (2 s (k + 1/2)^2)).
  // The metric window alone (0, the default) leaves 2 px at 1-1.5 m, where
  // the normals' noise (6 deg median on generated WRGBD-like frames) shatters
  // the comparator of Eq. 1-2. Then clamped as above.
  float target_noise_rad = 0.0f;
  // Kinect v1 axial noise: sigma_z = axial_noise_per_m * z^2 (1/m;
  // Khoshelham & Elberink 2012). Only read when target_noise_rad > 0.
  float axial_noise_per_m = 1.425e-3f;
  // Measure the coefficient on each frame instead (EstimateDepthNoise:
  // second differences of 1/z; paper/method_notes.md "Session 8: per-frame
  // depth noise"), falling back to axial_noise_per_m when the frame has too
  // few clean pixel triplets. Only with target_noise_rad > 0 (IsValid
  // rejects it otherwise: it would do nothing). Off by default.
  bool estimate_axial_noise = false;
  // Two 4-neighbours whose depths differ by more than
  // max_depth_change_factor * z form a depth discontinuity (unitless, like
  // PCL's IntegralImageNormalEstimation::setMaxDepthChangeFactor).
  float max_depth_change_factor = 0.02f;
  // A window needs at least this fraction of valid pixels, and at least 3,
  // for a normal; otherwise the normal is NaN (neighbourhood too sparse).
  float min_valid_fraction = 0.25f;

  bool IsValid(std::string* why) const;
};

// Per-pixel normals, indexed like the frame (i = v * width + u).
struct NormalImage {
  int width = 0;
  int height = 0;
  std::vector<Eigen::Vector3f> normals;  // unit, towards camera; NaN invalid
  std::vector<float> curvature;  // lambda_min / trace of the covariance; NaN invalid
  // The coefficient c (1/m) the noise-adaptive window used for this frame:
  // 0 when the window is off (target_noise_rad = 0); the option's
  // axial_noise_per_m, or with estimate_axial_noise the per-frame estimate
  // (or the option's value when noise_estimate->ok is false).
  float axial_noise_per_m = 0.0f;
  std::optional<DepthNoiseEstimate> noise_estimate;  // with estimate_axial_noise

  bool IsValid(std::size_t i) const { return std::isfinite(normals[i].x()); }
  std::size_t CountValid() const;
};

// Fails (kInvalidArgument) on bad options or an inconsistent frame.
Status EstimateOrganizedNormals(const Frame& frame,
                                const NormalOptions& options,
                                NormalImage* normals);

}  // namespace sg
