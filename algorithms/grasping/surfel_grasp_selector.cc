#include "algorithms/grasping/surfel_grasp_selector.h"

namespace sg {

Status SurfelGraspSelector::Select(const Frame& frame,
                                   const SegmentationResult& seg,
                                   std::vector<Grasp>* grasps) {
  return Select(frame, seg, nullptr, grasps);
}

Status SurfelGraspSelector::Select(const Frame& frame,
                                   const SegmentationResult& seg,
                                   const PointFeatures* features,
                                   std::vector<Grasp>* grasps) {
  last_stats_ = GraspSelectionStats();
  Status status =
      SelectGrasps(frame, seg, options_, grasps, &last_stats_, features);
  if (!status.ok()) {
    grasps->clear();
    last_stats_.message = status.message();
  }
  return status;
}

}  // namespace sg
