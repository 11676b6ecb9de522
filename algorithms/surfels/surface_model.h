// Parametric surfaces of surfels for the Ceres refiner (ceres_refiner.h):
// a plane, or a quadric height field over the surfel's plane, fit with
// Ceres (Levenberg-Marquardt, robust loss) to point-to-surface distance and
// normal-alignment residuals of a sample of the surfel's points.
//
// Plane: n . p + offset = 0, n unit and facing the camera (n . origin < 0).
// Quadric: in the plane's frame (origin on the plane, axes = [e1 e2 n]) a
// point has local coordinates q = axes^T (p - origin), and the surface is
//   z = h(x, y) = c0 x^2 + c1 x y + c2 y^2 + c3 x + c4 y + c5,
// with signed distance (q.z - h) / sqrt(1 + h_x^2 + h_y^2) (first order,
// exact on the plane) and unit normal axes (-h_x, -h_y, 1) / |.|.
// Residuals of a sample point (p_i, n_i) with depth noise s_d(z_i):
//   r_d = distance / s_d(z_i),   r_n = (n(p_i) - n_i) / s_n  (|.| ~ angle),
// under one rho (RobustLoss) per point: the fit minimises
// sum_i rho(r_d^2 + |r_n|^2) (a point is an outlier as a whole). The loss is
// applied inside one residual block per fit (each point's residuals scaled
// by sqrt(rho(s) / s), so Ceres' cost is exactly this sum; surface_model.cc).
// Ceres stays inside surface_model.cc.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "algorithms/surfels/surfel_options.h"

namespace sg {

enum class SurfaceKind { kNone, kPlane, kQuadric };
const char* SurfaceKindName(SurfaceKind kind);

struct SurfaceModel {
  SurfaceKind kind = SurfaceKind::kNone;
  // The plane (also the quadric's base plane).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;  // m
  // The quadric's frame and coefficients c0..c5 (kQuadric only).
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  std::array<double, 6> quadric{};

  // Signed distance (m, positive on the camera side) and unit surface normal
  // at p. kNone gives 0 and the plane normal.
  void Evaluate(const Eigen::Vector3f& p, float* distance_m,
                Eigen::Vector3f* normal_out) const;
};

// rho(s) of `loss` for a squared scaled residual s >= 0 (as Ceres' loss
// functions with scale 1 define it).
float RobustRho(RobustLoss loss, float s);

// r_d^2 + |r_n|^2 of one point against a model (squared, in noise
// scales). inv_sd = 1 / s_d.
float ScaledSquaredResidual(const SurfaceModel& model, const Eigen::Vector3f& p,
                            const Eigen::Vector3f& n, float inv_sd,
                            const CeresRefinementOptions& options);

// rho(r_d^2 + |r_n|^2) of one point against a model. inv_sd = 1 / s_d.
float GeometricCost(const SurfaceModel& model, const Eigen::Vector3f& p,
                    const Eigen::Vector3f& n, float inv_sd,
                    const CeresRefinementOptions& options);

// s_d(z) of CeresRefinementOptions::distance_scale_m, inverted.
inline float InverseDistanceScale(const CeresRefinementOptions& o, float z_m) {
  const float z2 = z_m * z_m;
  return 1.0f / (o.distance_scale_m * (z2 > 0.25f ? z2 : 0.25f));
}

// One point of a fit sample.
struct FitPoint {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // m, camera frame
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();  // unit, towards the camera
  double inv_sd = 1.0;                          // 1 / s_d(z), 1/m
};

enum class FitOutcome {
  kOk,
  kNoConvergence,  // LM hit max_solver_iterations; usable last iterate kept
  kFailed,         // Ceres failed or gave an unusable solution; model kept
};
const char* FitOutcomeName(FitOutcome outcome);

struct FitReport {
  FitOutcome outcome = FitOutcome::kOk;
  SurfaceKind kind = SurfaceKind::kNone;  // of the model after the fit
  double plane_rms_scaled = 0.0;  // RMS of r_d for the plane (units of s_d)
  double plane_cost = 0.0;        // sum of rho over the sample, plane
  double quadric_cost = -1.0;     // same for the quadric; < 0 if not tried
  int solver_iterations = 0;      // LM iterations, plane + quadric
};

// The fit of one surfel. Holds its Ceres problems (one residual block over
// all sample slots, built once) between calls: a refit rewrites the slots
// and warm-starts from the last model.
class SurfaceFitter {
 public:
  SurfaceFitter(const CeresRefinementOptions& options, int num_points);
  ~SurfaceFitter();
  SurfaceFitter(const SurfaceFitter&) = delete;
  SurfaceFitter& operator=(const SurfaceFitter&) = delete;

  int num_points() const;
  // The sample slots (num_points of them), to fill before Fit().
  std::vector<FitPoint>& points();
  // Fits the plane (warm start: *model's plane unless kind is kNone, else
  // the sample's principal plane), then the quadric by the selection rule.
  // On kFailed *model is left unchanged.
  FitReport Fit(SurfaceModel* model);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sg
