// The state of one CeresRefiner::Refine() call (ceres_refiner.h), shared
// by its three parts: the surface fits of the surfels
// (ceres_refinement_fits.cc), the reassignment of boundary points
// (ceres_reassignment.cc) and the round loop with its report
// (ceres_refiner.cc). Internal to the refiner: include only from those.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "algorithms/surfels/boundary_candidates.h"
#include "algorithms/surfels/fragments.h"
#include "algorithms/surfels/surface_model.h"
#include "algorithms/surfels/surfel_refiner.h"

namespace sg::ceres_refinement {

inline constexpr std::size_t kMaxDiagnostics = 64;

struct SurfelState {
  std::size_t count = 0;
  Eigen::Vector3d sum_lab = Eigen::Vector3d::Zero();
  double sum_beta = 0.0;
  Eigen::Vector3f mean_lab = Eigen::Vector3f::Zero();  // fixed within a round
  float mean_beta = 0.0f;
  std::unique_ptr<SurfaceFitter> fitter;  // built at the first fit
  std::vector<std::uint32_t> sample;      // pixel of each fit slot
  SurfaceModel model;
  bool frozen = false;  // no usable surface: no point leaves or joins it
  bool dirty = true;    // to be (re)fit
  std::size_t changed = 0;  // points moved in or out since the last fit
  double mean_cost = 0.0;   // mean E_k over the sample at the last fit
  double cost = 0.0;        // n_k * mean_cost
};

// The state of one Refine() call: surfels, their models and the labels.
class Refinement {
 public:
  Refinement(const RefinementInput& in, LabelImage* labels, RefinementSummary* summary);

  // Colour means of every surfel from its running sums (fixed within a
  // round's sweep).
  void UpdateMeans();
  // (Re)fits the dirty surfels (round 0: all) and updates their costs;
  // failed or unconverged fits become diagnostics.
  void FitDirty(int round);
  // One breadth-first sweep of the boundary (ceres_refiner.h); returns the
  // points moved. examined: points with another candidate; boundary: the
  // boundary points the round started from.
  std::size_t Reassign(std::size_t* examined, std::size_t* boundary);

  double TotalCost() const {
    double e = 0.0;
    for (const SurfelState& s : surfels_) e += s.cost;
    return e;
  }

  std::vector<SurfaceModel> Models() const {
    std::vector<SurfaceModel> m;
    for (const SurfelState& s : surfels_) m.push_back(s.model);
    return m;
  }

 private:
  // rho(zeta^2) of point i for surfel s (Eq. 8 term of E_k).
  float ColourCost(std::size_t i, const SurfelState& s) const {
    const PointFeatures& f = *in_.features;
    return RobustRho(opt_.loss, ZetaSquared(f.lab[i], f.beta_rad[i], s.mean_lab, s.mean_beta,
                                            inv_lab_, inv_beta_));
  }
  float PointCost(std::size_t i, Label k) const {
    const SurfelState& s = surfels_[k];
    const Eigen::Vector3f& p = in_.frame->points[i];
    return GeometricCost(s.model, p, in_.normals->normals[i], InverseDistanceScale(opt_, p.z()),
                         opt_) +
           opt_.colour_weight * ColourCost(i, s);
  }
  void CollectBoundary(const std::vector<std::uint8_t>& live_label);
  void Seed(std::vector<std::pair<std::uint32_t, int>>* queue);
  Label BestCandidate(std::size_t i, Label own, const Label* cand, int n) const;
  void Diagnose(int round, Label k, const std::string& what);
  void GatherSamples();
  void Move(std::size_t i, Label to) {
    const PointFeatures& f = *in_.features;
    for (const auto& [k, sign] : {std::pair{labels_[i], -1.0}, std::pair{to, 1.0}}) {
      SurfelState& s = surfels_[k];
      if (sign > 0) ++s.count;
      else --s.count;
      s.sum_lab += sign * f.lab[i].cast<double>();
      s.sum_beta += sign * f.beta_rad[i];
      ++s.changed;
    }
    const std::size_t v = i / static_cast<std::size_t>(labels_.width());
    --row_count_[labels_[i] * static_cast<std::size_t>(labels_.height()) + v];
    ++row_count_[to * static_cast<std::size_t>(labels_.height()) + v];
    labels_[i] = to;
  }

  const RefinementInput& in_;
  const CeresRefinementOptions& opt_;
  LabelImage& labels_;
  RefinementSummary& summary_;
  std::vector<SurfelState> surfels_;
  std::vector<std::uint8_t> queued_;  // per pixel; all 0 between passes
  std::vector<std::uint8_t> near_;    // per pixel; all 0 between passes
  std::vector<std::uint8_t> refit_;   // per surfel: refit after the last sweep
  std::vector<std::uint32_t> boundary_, moved_;  // of the last sweep
  std::vector<std::uint32_t> row_count_;  // [k * height + v]: points of k in row v
  bool have_boundary_ = false, restrict_seeds_ = false;
  BoundaryCandidates search_;
  float inv_lab_ = 1.0f, inv_beta_ = 1.0f;
  std::size_t suppressed_diagnostics_ = 0;
};

}  // namespace sg::ceres_refinement
