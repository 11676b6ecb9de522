// The outputs every method produces: surfels, object hypotheses and grasps,
// and the interfaces that the paper's method and every baseline implement.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "algorithms/core/frame.h"
#include "algorithms/core/label_image.h"
#include "algorithms/core/status.h"
#include "algorithms/core/timing.h"

namespace sg {

// A surfel: a smooth surface patch of the organized cloud (Sec. 3.1).
struct Surfel {
  Label id = kUnlabeled;                 // its value in surfel_labels
  std::vector<std::uint32_t> pixels;     // pixel indices i = v * width + u
  // Pixels on the frame border or with a 4-neighbour outside the surfel
  // (IsSurfelBoundaryPixel, algorithms/surfels/surfel_builder.h).
  std::vector<std::uint32_t> boundary;
  Eigen::Vector3f centroid_m = Eigen::Vector3f::Zero();
  Eigen::Vector3f mean_normal = Eigen::Vector3f::UnitZ();  // towards camera
  // Least-squares plane of its points (initialised: z = 0, normal +z).
  Eigen::Hyperplane<float, 3> plane{Eigen::Vector3f::UnitZ(), 0.0f};
  Eigen::Vector3f mean_lab = Eigen::Vector3f::Zero();      // CIE Lab
  float mean_beta_rad = 0.0f;            // mean local orientation (Eq. 3)
};

// An object hypothesis: a group of surfels (Sec. 3.2).
struct ObjectHypothesis {
  Label label = kUnlabeled;              // its value in object_labels
  std::vector<Label> surfels;            // member surfel ids
  std::size_t pixel_count = 0;
  int min_u_px = 0, min_v_px = 0, max_u_px = 0, max_v_px = 0;  // inclusive box
  bool is_support = false;               // the supporting plane / background
};

// A two-finger pinch grasp (Sec. 3.3, Eq. 9-10), camera frame, metres.
struct Grasp {
  Eigen::Vector3f p_g = Eigen::Vector3f::Zero();  // first grasping point
  Eigen::Vector3f q_g = Eigen::Vector3f::Zero();  // second grasping point
  Eigen::Matrix3f L_r = Eigen::Matrix3f::Identity();  // columns x, y, z of L^r
  Eigen::Vector3f approach_point_m = Eigen::Vector3f::Zero();  // p_ap
  Eigen::Vector3f approach_dir = Eigen::Vector3f::UnitZ();     // v_ap, unit
  Eigen::Isometry3f T_camera_gripper = Eigen::Isometry3f::Identity();  // L^g
  float width_m = 0.0f;                  // |p_g q_g|
  float pregrasp_opening_m = 0.0f;       // d_g(max)
  float score = 0.0f;                    // higher is better
  Label object = kUnlabeled;
  Label surfel = kUnlabeled;
  Eigen::Vector2f pixel_g = Eigen::Vector2f::Zero();
  Eigen::Vector2f pixel_q = Eigen::Vector2f::Zero();
  std::array<Eigen::Vector2f, 4> rect_px;  // Cornell convention
};

struct SegmentationResult {
  LabelImage surfel_labels;   // over-segmentation (surfels or superpixels)
  LabelImage object_labels;   // object hypotheses; empty if not produced
  std::vector<Surfel> surfels;
  std::vector<ObjectHypothesis> objects;
  StageTimings timings;
  std::string message;        // diagnostics, e.g. "refinement: 7 iterations"

  // One line: "<n> surfels, <m> objects in <t> ms".
  std::string Summary() const;
};

// Segments one frame. Implementations are stateless between calls: the same
// frame and options give the same result.
class Segmenter {
 public:
  virtual ~Segmenter() = default;
  virtual std::string name() const = 0;
  virtual Status Segment(const Frame& frame, SegmentationResult* result) = 0;
};

// Selects grasps on a segmented frame: the best grasp of each object, the
// overall best first.
class GraspSelector {
 public:
  virtual ~GraspSelector() = default;
  virtual std::string name() const = 0;
  virtual Status Select(const Frame& frame, const SegmentationResult& seg,
                        std::vector<Grasp>* grasps) = 0;
};

}  // namespace sg
