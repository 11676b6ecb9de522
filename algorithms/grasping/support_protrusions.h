// Not in the paper; a Cornell work-around behind
// GraspOptions::support_protrusion_m (0 = off, the default). Grouping can
// only group the surfels it is given, and on Cornell's flat objects (e.g.
// sunglasses lying on the white board) the surfel stage often leaves the
// object inside the table's surfel, so no hypothesis holds it and the grasp
// stage never sees it. This step looks inside the largest surfel of each
// support hypothesis (the plane itself) for connected regions of at least
// min_protrusion_pixels pixels lying more than support_protrusion_m above
// that surfel's plane (on the camera's side), and gives each region a
// surfel label of its own in a copy of the segmentation, as a one-surfel
// object of the support hypothesis (label kept, is_support false), the way
// grasp_support_minor_surfels treats the support's other surfels. Its normal
// is the plane's normal (a top surface; n_pm of Sec. 3.3).
// With protrusion_min_extent_m > 0 the same split is also applied to every
// other surfel (of any hypothesis, support or not) whose minor in-plane
// extent exceeds it: a surfel wider than the gripper can open in every
// direction cannot be pinch-grasped across, and when grouping did not mark
// the table as support (or the surfel stage left table and object in one
// surfel) the object is only found as such a protrusion; the new objects
// keep the owning hypothesis' label. With protrusion_colour_lab > 0 a pixel
// also protrudes when its Lab colour differs from the split surfel's median
// colour by more than that (Eq. 2's D_c) and it stands more than
// protrusion_colour_min_height_m above the plane (objects too thin for the
// height test).
#pragma once

#include "algorithms/core/frame.h"
#include "algorithms/core/results.h"
#include "algorithms/core/status.h"
#include "algorithms/grasping/grasp_options.h"
#include "algorithms/surfels/point_features.h"

namespace sg {

// Minor in-plane extent of a surfel, metres: sqrt(12 lambda_2), lambda_2 the
// middle eigenvalue of its points' covariance (every valid pixel, thinned to
// ~2000): the full width of a uniform strip of that variance.
float SurfelMinorExtentM(const Frame& frame, const Surfel& surfel);

// Writes into *out a copy of `seg` with the protrusions split off the
// support planes (surfel labels MaxLabel()+1, ...; the new surfels appended
// to out->surfels and their objects to out->objects). Returns the number of
// regions split off in *count (optional). `seg` is left unchanged; with the
// option off *out is a plain copy. `features` (optional): the surfel stage's
// point features of `frame`, whose Lab the colour test reads (PixelLab8;
// without them each candidate's colour is converted: the same values).
// Fails when sizes disagree.
Status SplitSupportProtrusions(const Frame& frame,
                               const SegmentationResult& seg,
                               const GraspOptions& options,
                               SegmentationResult* out, int* count = nullptr,
                               const PointFeatures* features = nullptr);

}  // namespace sg
