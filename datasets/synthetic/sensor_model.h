// A Kinect v1 (structured light) sensor model applied to a rendered Frame.
// In order: range limits, projector shadows, grazing-angle and random
// dropouts, axial noise, disparity quantisation. Invalid pixels get NaN points
// and label 0 in the ground-truth label images; colours, true normals and
// true depths are kept. Everything can be switched off (enabled = false, or
// per effect) to keep the exact geometry.
#pragma once

#include <cstdint>
#include <string>

#include "algorithms/core/frame.h"
#include "algorithms/core/status.h"

namespace sg::synth {

struct SensorModelOptions {
  // Master switch; false leaves the frame untouched.
  bool enabled = true;
  // Gaussian axial (depth) noise sigma(z) = axial_noise_coeff_per_m * z^2,
  // metres (Khoshelham & Elberink 2012: 1.425e-3 z^2 for the Kinect v1).
  bool axial_noise = true;
  double axial_noise_coeff_per_m = 1.425e-3;
  // Spatial correlation of that noise: a unit-variance field of iid normals
  // smoothed by a Gaussian of this standard deviation (pixels; 0 = iid per
  // pixel, the default, so generated data stays byte-identical). The Kinect
  // computes disparity by block matching, so adjacent pixels share most of
  // their error: 0.65 px reproduces the real osd-learn table's pixel-to-
  // pixel statistics (std of the first / second horizontal depth difference
  // over z^2: 1.60e-3 / 2.52e-3 per m, 74 % of adjacent pixels with equal
  // depth; iid noise gives 2.40e-3 / 4.16e-3 / 52 %), paper/method_notes.md
  // "Synthetic data". Not the default yet: every generator-based test would
  // need re-running with it.
  double axial_noise_correlation_px = 0.0;
  // Depth from disparity d = f b / z rounded to multiples of
  // disparity_step_px (the Kinect's 1/8 px sub-pixel disparity); f = fx.
  bool disparity_quantization = true;
  double disparity_step_px = 0.125;
  // Camera-projector baseline, metres; the projector sits at (+b, 0, 0) in
  // the camera frame, so shadows fall to the left (-u) of nearer surfaces.
  double baseline_m = 0.075;
  // Pixels the projector cannot see (occluded along the image row, which is
  // the epipolar line of a rectified x-offset projector) become invalid.
  bool projector_shadows = true;
  // Probability that a valid pixel is dropped at random, [0, 1).
  double dropout_probability = 0.002;
  // Surfaces seen at an incidence angle above this return nothing, radians
  // in (0, pi/2]; pi/2 disables (needs ground_truth.normals).
  double max_incidence_rad = 1.48;  // about 85 degrees
  // Measurable depth range of the sensor, metres.
  double min_depth_m = 0.4;
  double max_depth_m = 4.5;

  // All sensor effects off: the exact rendered geometry.
  static SensorModelOptions Off() {
    SensorModelOptions o;
    o.enabled = false;
    return o;
  }

  bool IsValid(std::string* why) const;
};

// Applies the model to `frame` (organized, with its intrinsics); the noise
// and dropouts are drawn from `seed` only, so the result is deterministic.
// Fails with kInvalidArgument on invalid options or an inconsistent frame.
Status ApplySensorModel(const SensorModelOptions& options, std::uint64_t seed,
                        Frame* frame);

}  // namespace sg::synth
