// The refinement objective of Sec. 3.1, maintained incrementally.
//
// For a point i of surfel s_k with reference centroid c_k and reference mean
// normal n_k (Eq. 5, measured as in the VFH of Rusu et al. 2010, ref. [30]):
//   v_n   = (p_i - c_k) / |p_i - c_k|
//   phi   = acos(n_i . v_n),  psi = acos(n_k . v_n)            in [0, pi]
//   alpha = atan2(rho, tau),  tau = n_k . n_i,
//           rho = w . n_i with w = n_k x (v_n x n_k) / |...|   in [-pi, pi]
// (w is the unit direction of v_n within the surfel's tangent plane; the
// paper's printed rho lacks an operand, this is the VFH reading.)
// Phi, Psi, Omega (Eq. 6) are num_bins histograms per surfel, normalised by
// the surfel's size n_k, and (Eq. 7)
//   C(S) = sum_k  RMS(Phi_k) + RMS(Psi_k) + RMS(Omega_k),
//   RMS(H) = sqrt(sum_j (H_j / n_k)^2 / n_b) = sqrt(sum_j H_j^2) / (n_k sqrt n_b).
// Each histogram keeps sum_j H_j^2, so moving one point changes C in O(1).
// The reference (c_k, n_k) of a surfel stays fixed while points move (the
// bins of a point depend on it); RefreshReferences() re-takes it from the
// live sums for surfels that drifted, rebuilding only their histograms.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "algorithms/core/frame.h"
#include "algorithms/core/label_image.h"
#include "algorithms/normals/organized_normals.h"
#include "algorithms/surfels/point_features.h"

namespace sg {

// The three bins of one point against one reference (exposed for tests).
std::array<std::uint8_t, 3> PointBins(const Eigen::Vector3f& p,
                                      const Eigen::Vector3f& n,
                                      const Eigen::Vector3f& centroid,
                                      const Eigen::Vector3f& surfel_normal,
                                      int num_bins);

class SurfelObjective {
 public:
  struct Reference {
    Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
    Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();
  };

  // From scratch: references, histograms and sums of every surfel of
  // `labels` (labels 1..MaxLabel; pixels labelled must have valid features).
  SurfelObjective(const Frame& frame, const NormalImage& normals,
                  const PointFeatures& features, LabelImage labels,
                  int num_bins);

  const LabelImage& labels() const { return labels_; }
  int num_surfels() const { return static_cast<int>(count_.size()) - 1; }
  double cost() const { return cost_; }     // C(S), Eq. 7
  double SurfelTerm(Label k) const;         // the k-th summand of Eq. 7
  std::size_t size(Label k) const { return count_[k]; }
  Eigen::Vector3f MeanLab(Label k) const;
  float MeanBeta(Label k) const;
  Eigen::Vector3f LiveCentroid(Label k) const;
  Eigen::Vector3f LiveMeanNormal(Label k) const;
  const Reference& reference(Label k) const { return reference_[k]; }

  // Moves pixel i (labelled, valid) to surfel `to` (1..K), updating sums,
  // histograms and C(S) in O(1).
  void Move(std::size_t i, Label to);

  // For each listed surfel whose live centroid moved more than max_shift_m
  // or whose live mean normal turned more than max_turn_rad from its
  // reference: takes a new reference and rebuilds its histograms (O(size)).
  // Returns the previous references of the refreshed surfels.
  std::vector<std::pair<Label, Reference>> RefreshReferences(
      const std::vector<Label>& surfels, float max_shift_m, float max_turn_rad);
  // Puts back references returned by RefreshReferences().
  void RestoreReferences(const std::vector<std::pair<Label, Reference>>& old);

  // Re-sums C(S) from the per-surfel terms (O(K)) to shed rounding drift.
  void ResumCost();

 private:
  struct Histograms {
    std::vector<std::uint32_t> bins;  // 3 * num_bins: Phi | Psi | Omega
    std::array<double, 3> sum_sq{0, 0, 0};
  };
  void CountBins(const std::array<std::uint8_t, 3>& b, Histograms* h) const;
  void AddPoint(std::size_t i, Label k);
  void RemovePoint(std::size_t i, Label k);
  void RebuildHistograms(Label k);

  const Frame& frame_;
  const NormalImage& normals_;
  const PointFeatures& features_;
  LabelImage labels_;
  int num_bins_;
  double inv_sqrt_bins_;
  double cost_ = 0.0;
  std::vector<std::array<std::uint8_t, 3>> point_bins_;  // per pixel
  std::vector<std::uint32_t> slot_;                      // index in members_
  std::vector<std::vector<std::uint32_t>> members_;      // pixels per surfel
  std::vector<std::size_t> count_;
  std::vector<Eigen::Vector3d> sum_p_, sum_n_, sum_lab_;
  std::vector<double> sum_beta_;
  std::vector<Reference> reference_;
  std::vector<Histograms> hist_;
};

}  // namespace sg
