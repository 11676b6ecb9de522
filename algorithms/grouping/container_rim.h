// Open containers (not in the paper; GroupingOptions::container,
// paper/method_notes.md "Sec. 3.2 Grouping", session 7). The inside and
// the outside wall of a bowl, pot or cup standing on the support are never
// 3D-adjacent where both are seen: at the near rim the outer wall is in
// front of the far inside wall (1 px apart in the image, 4-10 cm in 3D),
// and at the rim's lateral ends both walls are seen at grazing angles and
// their pixels are invalid. What joins them is the rim: the outer wall's
// upper outline (the near rim) is an arc of a circle parallel to the
// support, and everything seen over it that belongs to the container (the
// far inside wall, the bottom) lies inside that circle and below it.
//
// The test, for a pair (N, F) of surfels of different hypotheses, neither
// in the support or background:
//   0. N is a wall: its mean normal is at least min_wall_angle_rad from the
//      support's normal (an object's top face is not an outer wall);
//   1. N occludes F along a rim: at least min_rim_pixels boundary pixels of
//      N have a pixel of F within window_radius_px whose point is at least
//      occlusion_margin_m farther along its ray (a depth edge, N in front);
//   2. the rim points of N (its contacts with every F behind it; those
//      with this F alone when the whole rim fails the test), projected on the
//      support plane, fit a circle (algebraic least squares) of radius in
//      [min_radius_m, max_radius_m] with RMS residual <= max_rim_rms_m,
//      spanning at least min_arc_angle_rad around its centre, convex towards
//      the camera (the centre farther than the rim's mean), and lie at one
//      height above the support (standard deviation <= max_rim_height_sd_m): a
//      rim, not a straight box edge or a vertical silhouette;
//   3. at least min_inside_fraction of F's points project within the circle
//      (radius + radius_margin_m) and lie no higher above the support than
//      the rim's mean height + height_margin_m: F is inside the container,
//      not an object behind it (outside the circle: solids do not
//      interpenetrate) nor one standing on it (above the rim).
#pragma once

#include <string>
#include <vector>

#include "algorithms/core/frame.h"
#include "algorithms/core/label_image.h"
#include "algorithms/core/results.h"
#include "algorithms/grouping/plane_fit.h"
#include "algorithms/grouping/surfel_stats.h"

namespace sg {

// No paper values: the defaults were chosen on osd-learn (the only OSD split
// here; method_notes gives the sensitivity) and the generated bowl's
// hemispherical outer wall (mean normal 42 deg from the table's: hence a
// 30 deg wall bound; osd-learn's walls are 78-90 deg, box tops 2-12 deg).
struct ContainerOptions {
  // Off = the paper (adjacency and co-planarity only).
  bool enabled = false;
  int window_radius_px = 2;                // search window half-size, pixels
  float min_wall_angle_rad = 0.52359878f;  // 30 deg, N's normal to support
  float occlusion_margin_m = 0.01f;        // depth step of the near rim, metres
  int min_rim_pixels = 20;                 // rim contacts of N with F
  float min_radius_m = 0.02f;              // rim circle radius bounds, metres
  float max_radius_m = 0.25f;
  float max_rim_rms_m = 0.004f;          // circle fit residual, metres
  float min_arc_angle_rad = 1.0471976f;  // 60 deg of the rim seen
  float max_rim_height_sd_m = 0.015f;    // rim height spread, metres
  float radius_margin_m = 0.01f;         // inside the circle, metres
  float height_margin_m = 0.01f;         // not above the rim, metres
  float min_inside_fraction = 0.9f;      // of F's points, in [0, 1]

  bool IsValid(std::string* why) const;
};

// One surfel pair that passes the test.
struct ContainerPair {
  int near_index = -1;  // N (the outer wall), index into geometry
  int far_index = -1;   // F (inside wall or bottom)
};

// Tests every pair of surfels (indices into geometry) for which
// eligible[k] is true and group_of[k] differs. `labels` are the surfel
// labels aligned with frame; `surfels` the Surfel list (its boundary lists,
// IsSurfelBoundaryPixel, are where N's rim is looked for) and `geometry`
// (GatherSurfelGeometry) are indexed alike; `index_of` maps a label to that
// index (-1 none); `support` is the support plane (normal towards the
// camera).
std::vector<ContainerPair> FindContainerPairs(
    const Frame& frame, const LabelImage& labels,
    const std::vector<Surfel>& surfels,
    const std::vector<SurfelGeometry>& geometry,
    const std::vector<int>& index_of, const std::vector<char>& eligible,
    const std::vector<int>& group_of, const PlaneFit& support,
    const ContainerOptions& options);

}  // namespace sg
