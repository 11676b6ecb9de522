// Per-frame estimate of the depth sensor's axial noise coefficient c of
// sigma_z = c z^2 (NormalOptions::axial_noise_per_m), measured on the frame
// itself, so that the noise-adaptive normal window fits each sensor and each
// pre-processing of its depth (paper/method_notes.md "Session 8: per-frame
// depth noise").
//
// Method. The inverse depth w = 1/z of a plane n . p = d seen through a
// pinhole is affine in the pixel: p = z (u', v', 1) gives
// 1/z = n . (u', v', 1) / d. So the second difference of w along a row,
// w(u-1, v) - 2 w(u, v) + w(u+1, v), and along a column vanishes on every
// plane, whatever its tilt, and nearly so on smooth curved surfaces (a
// sphere of radius R adds about 1/(fx^2 R): 8e-5 /m for R = 4 cm at
// fx = 570, against 3.5e-3 /m for Kinect noise). Axial noise
// sigma_z = c z^2 is noise of constant standard deviation c in w
// (dw = -dz / z^2; for a structured-light or stereo sensor c is the
// disparity noise over fx times the baseline), so with independent noise per
// pixel each second difference has standard deviation sqrt(6) c at every
// depth, and the maximum-likelihood fit of sigma_z = c z^2 to all of them is
// c^2 = mean(d^2) / 6, pooled over the depths; per direction (along rows,
// along columns), and c^2 is the mean of the two, since a square window's
// plane fit sees both alike.
// - Skipped: triplets with an invalid point (Frame::IsValidPoint) or a depth
//   discontinuity between adjacent pixels (|z_a - z_b| >
//   max_depth_change_factor * min(z_a, z_b), the normals' edge rule).
// - Outliers left (creases, mixed pixels at edges, flying pixels) are
//   removed by iterated clip_sigmas-sigma clipping until the kept set no
//   longer changes; the variance is corrected for the truncation of a normal
//   distribution at +-clip_sigmas sigma. Not median / MAD: depth from
//   quantised disparity makes most second differences exactly 0 on raw
//   Kinect frames, so the MAD is 0 there.
// - What it measures is the per-pixel noise the plane fit of a normal
//   window sees: disparity quantisation counts as noise (uniform, step /
//   sqrt(12)), hole-filled or smoothed depth reads smoother, and noise
//   correlated between neighbours reads as its uncorrelated part.
// Cost: one pass over half the rows (DepthNoiseOptions::row_stride) and a
// few vectorised passes over the squares (about 10 clipping rounds).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "algorithms/core/frame.h"
#include "algorithms/core/status.h"

namespace sg {

struct DepthNoiseOptions {
  // Adjacent pixels whose depths differ by more than this times the smaller
  // depth form a discontinuity (unitless;
  // NormalOptions::max_depth_change_factor).
  float max_depth_change_factor = 0.02f;
  // Blocks of three rows start every row_stride rows (>= 3): the three
  // rows' horizontal triplets and the middle row's vertical ones. 6 reads
  // half the rows (the cost is mostly reading the points) and gives about
  // 0.2 M second differences at 640 x 480.
  int row_stride = 6;
  // Fewer kept second differences than min_samples / 2 along the rows or
  // along the columns: no estimate (ok = false).
  int min_samples = 1000;
  // Clipping threshold in standard deviations (> 1).
  float clip_sigmas = 3.0f;
  // Bin width of the per-depth diagnostic DepthNoiseEstimate::bins (m; 0,
  // the default: no bins, one pass less; e.g. 0.25 to check the z^2 model).
  float bin_width_m = 0.0f;

  bool IsValid(std::string* why) const;
};

// The coefficient measured in one depth range [z_min_m, z_max_m).
struct DepthNoiseBin {
  float z_min_m = 0.0f, z_max_m = 0.0f;
  std::size_t samples = 0;
  double axial_noise_per_m = 0.0;
};

struct DepthNoiseEstimate {
  // false: too few clean triplets (tiny, empty or all-invalid frame, or all
  // edges); axial_noise_per_m is 0 then and `message` says why.
  bool ok = false;
  // c of sigma_z = c z^2 (1/m): sqrt of the mean of the two directions' c^2.
  double axial_noise_per_m = 0.0;
  // The same from the second differences along the rows / the columns
  // alone (they differ where the noise is anisotropic, as raw Kinect depth).
  double row_noise_per_m = 0.0, column_noise_per_m = 0.0;
  std::size_t candidates = 0;  // clean triplets (before clipping)
  std::size_t samples = 0;     // kept after clipping
  double zero_fraction = 0.0;  // kept second differences that are exactly 0
  // Per depth bin with >= 100 kept samples, ascending depth (diagnostic of
  // the z^2 model: constant c across bins when it holds).
  std::vector<DepthNoiseBin> bins;
  std::string message;  // one line: the value and its support, or why none
};

// Fails (kInvalidArgument) on bad options or an inconsistent frame; any
// consistent frame, however small or invalid, gives an estimate (ok or not).
Status EstimateDepthNoise(const Frame& frame, const DepthNoiseOptions& options,
                          DepthNoiseEstimate* estimate);

}  // namespace sg
