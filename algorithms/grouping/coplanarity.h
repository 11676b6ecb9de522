// The co-planarity test of Sec. 3.2 / Fig. 4E-H, for surfels that are not
// adjacent and have no convex relation (e.g. the parts of a table split by
// an object in front of it). Two surfels are co-planar when
//   1. their mean normals differ by less than an angle, and
//   2. they are aligned: the histograms of the signed distances of each
//      surfel's points from the combined plane (the least-squares plane of
//      the union of their points, FitPlane) intersect. Each histogram is
//      normalised by its surfel's point count, so the intersection
//      sum_b min(H_k(b), H_j(b)) is in [0, 1]; points beyond the histogram
//      range count in neither, which lowers the intersection.
//   3. (added) the combined plane fits about as well as the surfels' own
//      planes: its RMS residual exceeds the larger of theirs by at most
//      max_rms_increase_m. Without it two parallel planes a few cm apart,
//      side by side, pass 1-2: the combined plane tilts to pass through both
//      and both histograms smear over the same range.
//   4. (added) each surfel's centroid lies within max_centroid_distance_m
//      of the other surfel's own plane. The combined plane of two small
//      surfels far apart tilts to pass through both even when they lie in
//      parallel planes centimetres apart (an object top and the floor
//      beyond the table), so 2-3 do not see the offset.
// The paper gives no values; the defaults are documented in
// paper/method_notes.md ("Sec. 3.2 Grouping").
#pragma once

#include <string>

#include "algorithms/grouping/plane_fit.h"
#include "algorithms/grouping/surfel_stats.h"

namespace sg {

struct CoplanarityOptions {
  // Largest angle between the two mean normals, radians (10 deg).
  float max_normal_angle_rad = 0.17453293f;
  // Histogram of distances from the combined plane: `histogram_bins` equal
  // bins over [-histogram_range_m, +histogram_range_m] (2 mm bins).
  int histogram_bins = 20;
  float histogram_range_m = 0.02f;
  // Smallest histogram intersection that counts as aligned, in [0, 1].
  float min_intersection = 0.5f;
  // Largest RMS residual of the combined plane beyond the larger of the two
  // surfels' own RMS residuals, metres (criterion 3).
  float max_rms_increase_m = 0.003f;
  // Largest distance of either surfel's centroid from the other's own
  // plane, metres (criterion 4); 0 = off.
  float max_centroid_distance_m = 0.01f;
  // Not in the paper (off = the paper): the paper tests only surfels that
  // have no convex relation with any surfel. With occluded_parts, a pair in
  // which either surfel has one (a box's top, folded with its front) is
  // tested too when the image gap between the two is covered by something
  // at least occluder_margin_m nearer to the camera than their combined
  // plane (occlusion_gap.h): the two parts of an object split by an
  // occluder in front of it (OSD "occluded objects").
  bool occluded_parts = false;
  float occluder_margin_m = 0.01f;  // metres, along the pixel's ray

  bool IsValid(std::string* why) const;
};

struct CoplanarityResult {
  bool coplanar = false;
  float normal_angle_rad = 0.0f;
  float intersection = 0.0f;    // 0 when the normal test already failed
  float rms_increase_m = 0.0f;  // combined RMS - max(own RMS)
  // max over both of |centroid of one from the plane of the other|, metres.
  float centroid_distance_m = 0.0f;
  PlaneFit combined;  // valid when the normal test passed
};

// Tests a and b (order does not matter). Surfels without points or plane
// are never co-planar.
CoplanarityResult TestCoplanarity(const SurfelGeometry& a,
                                  const SurfelGeometry& b,
                                  const CoplanarityOptions& options);

}  // namespace sg
