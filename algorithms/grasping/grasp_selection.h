// Grasp synthesis and selection on a segmented frame (Sec. 3.3, Eq. 9-10 of
// Asif et al. 2014).
//
// For every object hypothesis that is not the support / background
// (ObjectHypothesis::is_support), for every member surfel:
//   1. boundary points with alpha / beta normals (surfel_boundary.h);
//   2. reflection-symmetric pairs that fit the gripper (symmetric_pairs.h),
//      each a hypothesis G_s = {p_g, q_g, L^r, p_ap} (MakeGrasp);
// then the object's hypotheses (all its surfels together) are
//   3. ranked by increasing distance to the mean of their surfel (the
//      surfel centroid; GraspRankDistance: of p_m, or of the two grasping
//      points), ties kept in generation order;
//   4. evaluated in that order with the shape descriptor at both grasping
//      points (shape_descriptor.h); the first hypothesis whose two points
//      are both free is the object's grasp.
// The output holds one grasp per object that has one, the overall best
// (highest score, i.e. closest to its surfel's mean) first; ties by object
// label.
//
// Grasp fields (camera frame, metres; see paper/method_notes.md):
//   p_g, q_g          the measured 3D points of the two boundary pixels;
//   L_r               GraspReferenceFrame(p_g, q_g, n_pm), columns x y z;
//   n_pm              the surfel's surface normal (SurfelSurfaceNormal),
//                     facing the camera;
//   approach_point_m  p_ap = p_m + d_al n_pm (d_al = approach_distance_m);
//   approach_dir      -z of L^r: the final straight motion p_ap -> p_m;
//   T_camera_gripper  L^g at the grasp configuration: rotation = L_r
//                     (z^{L^g} = n_pm, x^{L^g} = p_g q_g, y = z x x),
//                     origin p_m; X_camera = T_camera_gripper * X_gripper.
//                     The pre-grasp pose is the same rotation at p_ap;
//   width_m           |p_g q_g|;  pregrasp_opening_m = max_opening_m;
//   score             1 / (1 + GraspRankDistanceM / score_scale_m);
//   pixel_g, pixel_q  the (u, v) pixels of p_g and q_g;
//   rect_px           Cornell rectangle (GraspRectangleFor).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "algorithms/core/frame.h"
#include "algorithms/core/results.h"
#include "algorithms/core/status.h"
#include "algorithms/grasping/grasp_options.h"
#include "algorithms/grasping/surfel_boundary.h"
#include "algorithms/grasping/symmetric_pairs.h"
#include "algorithms/surfels/point_features.h"

namespace sg {

// Counters of one SelectGrasps call, for report.json and diagnostics.
struct GraspSelectionStats {
  int objects = 0;  // non-support object hypotheses
  int surfels = 0;  // their surfels given a boundary
  int boundary_points = 0;
  int hypotheses = 0;  // symmetric pairs = generated G_s
  int evaluated = 0;   // hypotheses whose descriptors were computed
  int rejected = 0;    // of those, discarded by the descriptor
  int objects_with_grasp = 0;
  std::string message;  // one line; explains an empty result
};

// The Cornell rectangle of a grasp: centred on the midpoint of pixel_g and
// pixel_q; corner 0 -> 1 along pixel_g -> pixel_q (the closing direction),
// length |pixel_q - pixel_g| + 2 rect_margin_m in pixels; corner 1 -> 2 along
// the finger, finger_width_m in pixels; metres become pixels at depth z
// (px = m * (fx + fy) / 2 / z).
std::array<Eigen::Vector2f, 4> GraspRectangleFor(
    const Eigen::Vector2f& pixel_g, const Eigen::Vector2f& pixel_q, float z_m,
    const CameraIntrinsics& intrinsics, const GraspOptions& options);

// The rank distance of the hypothesis (p_g, q_g) on `surfel`
// (GraspRankDistance): |p_m - c| or sqrt(|p_m - c|^2 + |p_g q_g|^2 / 4), c =
// the surfel mean; smaller ranks first.
float GraspRankDistanceM(const Eigen::Vector3f& p_g, const Eigen::Vector3f& q_g,
                         const Surfel& surfel, const GraspOptions& options);

// Builds the complete Grasp of a symmetric pair of `boundary` (a boundary
// of `surfel`, which belongs to `object`).
Grasp MakeGrasp(const SurfelBoundary& boundary, const SymmetricPair& pair,
                const Surfel& surfel, Label object,
                const CameraIntrinsics& intrinsics,
                const GraspOptions& options);

// True when the shape descriptors of both grasping points are free.
Status GraspIsCollisionFree(const Frame& frame, const LabelImage& surfel_labels,
                            const Grasp& grasp, const GraspOptions& options,
                            bool* free);

// All hypotheses G_s of one surfel, unranked (steps 1-2).
Status GenerateSurfelGrasps(const Frame& frame, const LabelImage& surfel_labels,
                            const Surfel& surfel, Label object,
                            const GraspOptions& options,
                            std::vector<Grasp>* grasps,
                            GraspSelectionStats* stats);

// Steps 1-4 on a segmented frame. A frame without any graspable object is
// not an error: Ok, no grasps, and stats->message says why. Fails on invalid
// options, an empty or inconsistent frame, a surfel label image that does
// not match it, or an object listing a surfel that does not exist.
// `features` (optional): the surfel stage's point features of `frame`; the
// colour protrusion test reads their Lab instead of converting the frame's
// colours (SplitSupportProtrusions; the same values, so the same grasps).
Status SelectGrasps(const Frame& frame, const SegmentationResult& seg,
                    const GraspOptions& options, std::vector<Grasp>* grasps,
                    GraspSelectionStats* stats,
                    const PointFeatures* features = nullptr);

}  // namespace sg
