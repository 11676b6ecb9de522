// The paper's grasp selection (Sec. 3.3) as a GraspSelector: SelectGrasps
// with fixed options. Stateless between calls except for the diagnostics of
// the last call (last_stats()).
#pragma once

#include <string>
#include <vector>

#include "algorithms/core/results.h"
#include "algorithms/grasping/grasp_options.h"
#include "algorithms/grasping/grasp_selection.h"
#include "algorithms/surfels/point_features.h"

namespace sg {

class SurfelGraspSelector : public GraspSelector {
 public:
  explicit SurfelGraspSelector(GraspOptions options = {}) : options_(options) {}

  std::string name() const override { return "surfelgrasp"; }

  // The best grasp of each non-support object, the overall best first.
  // Ok with no grasps when no object is graspable (last_stats().message
  // says why); errors as SelectGrasps.
  Status Select(const Frame& frame, const SegmentationResult& seg,
                std::vector<Grasp>* grasps) override;
  // The same, reusing the surfel stage's point features of `frame` (may be
  // null): the colour protrusion test reads their Lab (SelectGrasps).
  Status Select(const Frame& frame, const SegmentationResult& seg,
                const PointFeatures* features, std::vector<Grasp>* grasps);

  const GraspOptions& options() const { return options_; }
  const GraspSelectionStats& last_stats() const { return last_stats_; }

 private:
  GraspOptions options_;
  GraspSelectionStats last_stats_;
};

}  // namespace sg
