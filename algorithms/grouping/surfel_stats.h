// Per-surfel statistics computed from an organized frame and a surfel label
// image: the Surfel struct of algorithms/core/results.h, and the compact
// per-surfel geometry the grouping stage (Sec. 3.2) works on.
//
// ComputeSurfelStats is public so that any stage producing a label image
// (the surfel stage of Sec. 3.1, a superpixel baseline, a test) can fill the
// Surfel list the grouping stage reads.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "algorithms/core/frame.h"
#include "algorithms/core/label_image.h"
#include "algorithms/core/results.h"
#include "algorithms/core/status.h"

namespace sg {

// Fills one Surfel per distinct non-zero label of `labels`, ordered by label:
// id, pixels (labelled pixels with a valid point), boundary (labelled pixels
// on the frame border or with a 4-neighbour of another label, 0 included:
// IsSurfelBoundaryPixel, as BuildSurfels), centroid_m, plane (least
// squares, FitPlane, normal towards the camera), mean_normal (the normalised
// mean of `normals` over the surfel when given, each flipped towards the
// camera first; else the plane normal) and mean_lab (CIE Lab, D65, of the
// frame colours). mean_beta_rad needs the neighbourhood orientation of Eq. 3,
// which belongs to the surfel stage: it is left 0 here.
// Surfels with fewer than 3 valid points or collinear points keep a plane
// through their centroid facing the camera. Fails when labels and frame
// disagree in size or `normals` has the wrong size.
Status ComputeSurfelStats(const Frame& frame, const LabelImage& labels,
                          const std::vector<Eigen::Vector3f>* normals,
                          std::vector<Surfel>* surfels);

// The geometry of one surfel as the grouping tests see it.
struct SurfelGeometry {
  Label id = kUnlabeled;
  // Valid points of the surfel, metres; at most a cap (evenly strided in
  // raster order) when the surfel is large, see GatherSurfelGeometry.
  std::vector<Eigen::Vector3f> points_m;
  std::size_t valid_point_count = 0;  // before the cap
  std::size_t pixel_count = 0;        // labelled pixels, valid or not
  Eigen::Vector3f centroid_m = Eigen::Vector3f::Zero();
  // Least-squares plane n . x + offset = 0 of points_m, n towards the camera.
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();
  float offset_m = 0.0f;
  bool has_plane = false;    // false: too few or degenerate points
  float plane_rms_m = 0.0f;  // RMS distance of points_m from the plane
  // Mean surface normal, towards the camera (Surfel::mean_normal, or the
  // plane normal when the Surfel has none).
  Eigen::Vector3f mean_normal = Eigen::Vector3f::UnitZ();

  float SignedDistance(const Eigen::Vector3f& p) const {
    return normal.dot(p) + offset_m;
  }
};

// Collects the geometry of every surfel in `surfels` (ids must be the labels
// of `labels`) from the frame's points, at most `max_points` points each
// (0 = no cap). `geometry` is indexed like `surfels`. Fails when sizes
// disagree, a surfel id is 0 or repeated, or a label of the image has no
// Surfel.
Status GatherSurfelGeometry(const Frame& frame, const LabelImage& labels,
                            const std::vector<Surfel>& surfels,
                            std::size_t max_points,
                            std::vector<SurfelGeometry>* geometry);

}  // namespace sg
