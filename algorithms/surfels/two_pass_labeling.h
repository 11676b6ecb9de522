// Initial segmentation of Sec. 3.1: the comparator of Eq. 1 with the distance
// D_c of Eq. 2, and the two-pass labelling of Shapiro & Stockman (2001) with
// union-find over the left, left-top and top neighbours of each pixel.
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/core/frame.h"
#include "algorithms/core/status.h"
#include "algorithms/core/timing.h"
#include "algorithms/normals/organized_normals.h"
#include "algorithms/surfels/point_features.h"
#include "algorithms/surfels/surfel_options.h"

namespace sg {

// Expected distance (m) between two points d_px pixels apart on a smooth
// surface at depth z_m: the fronto-parallel footprint d_px * z / fx plus the
// sensor's depth step depth_step_per_m2 * z^2. The proximity term of Eq. 2 is
// normalised by it.
inline float LocalSpacingM(float z_m, float d_px, float fx_px,
                           float depth_step_per_m2) {
  return d_px * z_m / fx_px + depth_step_per_m2 * z_m * z_m;
}

// D_c of Eq. 2 between valid pixels i and j, d_px pixels apart (1 or sqrt 2),
// each term normalised as documented in ComparatorOptions.
float ComparatorDistance(const Frame& frame, const PointFeatures& features,
                         const ComparatorOptions& options, std::size_t i,
                         std::size_t j, float d_px);

// Eq. 1 over the frame, then union-find. labels[i] = 0 for pixels without a
// valid point and normal, else a segment id in 1..*num_segments, numbered in
// raster order of first appearance. Fails on mismatched sizes.
Status TwoPassLabeling(const Frame& frame, const PointFeatures& features,
                       const ComparatorOptions& options,
                       std::vector<std::uint32_t>* labels,
                       std::uint32_t* num_segments);

// ComputePointFeatures and then TwoPassLabeling, fused: the first pass labels
// each row as soon as the features stage has finished it, while the row's
// points and features are still in cache (the separate calls read the 3.7 MB
// points and the beta / gamma arrays back from memory). The same features,
// labels and count as the two calls, and the same failures. When `timings`
// is given, appends "features" and "two_pass" (the labelling rows and the
// second pass) in that order; the fused call's CPU time is split between
// them in proportion to their wall time.
Status ComputeFeaturesAndTwoPass(const Frame& frame, const NormalImage& normals, int sigma_px,
                                 const ComparatorOptions& options, PointFeatures* features,
                                 std::vector<std::uint32_t>* labels,
                                 std::uint32_t* num_segments, StageTimings* timings = nullptr);

}  // namespace sg
