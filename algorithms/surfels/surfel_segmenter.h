// The surfel stage of the paper's method (Sec. 3.1) as a Segmenter:
// normals -> features (beta, gamma, Lab) -> comparator + two-pass labelling
// -> fragment absorption -> refinement (annealing by default) -> surfels.
// Fills SegmentationResult::surfel_labels, surfels and per-stage timings
// ("normals", "features", "two_pass", "fragments", "refinement",
// "surfel_records"); object_labels stay empty (Sec. 3.2 is another stage).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "algorithms/core/results.h"
#include "algorithms/surfels/surfel_options.h"
#include "algorithms/surfels/surfel_refiner.h"

namespace sg {

// Everything the stage computes, for the pipeline, benchmarks and reports.
struct SurfelStageOutput {
  NormalImage normals;
  PointFeatures features;
  // Before fragment absorption (with the pieces of the normal-mode split).
  std::uint32_t two_pass_segments = 0;
  int split_segments = 0;  // two-pass segments cut by the normal-mode split
  LabelImage initial_labels;            // S: after fragment absorption
  LabelImage labels;                    // S*: after refinement
  RefinementSummary refinement;
  std::vector<Surfel> surfels;          // of `labels`
  StageTimings timings;
};

// Fails with kInvalidArgument on bad options or an inconsistent frame, and
// kFailedPrecondition when the frame has no valid point or no surfel.
Status SegmentSurfels(const Frame& frame, const SurfelOptions& options,
                      SurfelStageOutput* output,
                      const RefinementObserver& observer = {});

class SurfelSegmenter : public Segmenter {
 public:
  explicit SurfelSegmenter(SurfelOptions options = {})
      : options_(std::move(options)) {}
  std::string name() const override { return "surfels"; }
  Status Segment(const Frame& frame, SegmentationResult* result) override;
  // The same; with `features` non-null it also receives the stage's point
  // features of `frame` (moved out, not copied), e.g. for the grasp stage's
  // colour test (the pipeline).
  Status Segment(const Frame& frame, SegmentationResult* result,
                 PointFeatures* features);
  const SurfelOptions& options() const { return options_; }
  // The refinement of the last successful Segment() (cost per iteration or
  // round, termination, diagnostics).
  const RefinementSummary& last_refinement() const { return last_refinement_; }
  // The noise-adaptive normal window of the last successful Segment():
  // NormalImage::axial_noise_per_m (0: window off) and noise_estimate.
  float last_axial_noise_per_m() const { return last_axial_noise_per_m_; }
  const std::optional<DepthNoiseEstimate>& last_noise_estimate() const {
    return last_noise_estimate_;
  }

 private:
  SurfelOptions options_;
  RefinementSummary last_refinement_;
  float last_axial_noise_per_m_ = 0.0f;
  std::optional<DepthNoiseEstimate> last_noise_estimate_;
};

}  // namespace sg
