#include "algorithms/pipeline.h"

#include <cstdio>
#include <utility>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "algorithms/grasping/surfel_grasp_selector.h"
#include "algorithms/surfels/surfel_segmenter.h"

namespace sg {

bool MethodOptions::IsValid(std::string* why) const {
  std::string inner;
  auto fail = [&](const char* stage) {
    if (why != nullptr) *why = std::string(stage) + ": " + inner;
    return false;
  };
  if (!surfels.IsValid(&inner)) return fail("surfels");
  if (!grouping.IsValid(&inner)) return fail("grouping");
  if (!grasping.IsValid(&inner)) return fail("grasping");
  return true;
}

std::string PipelineResult::Summary() const {
  char line[160];
  std::snprintf(line, sizeof(line),
                "%zu surfels, %zu objects, %zu grasps in %.1f ms",
                segmentation.surfels.size(), segmentation.objects.size(),
                grasps.size(), total_ms());
  return line;
}

Status SurfelGraspPipeline::Run(const Frame& frame,
                                const MethodOptions& options,
                                PipelineResult* result) const {
  std::string why;
  if (!options.IsValid(&why))
    return InvalidArgumentError("method options: " + why);
  *result = PipelineResult{};
  SegmentationResult& seg = result->segmentation;
  SurfelSegmenter segmenter(options.surfels);
  // The surfel stage's point features are kept for the grasp stage only
  // when its colour test reads their Lab (otherwise they are freed with the
  // stage, as before: no memory held through grouping and grasping).
  const GraspOptions& grasping = options.grasping;
  const bool keep_features = options.run_grasping &&
                             grasping.support_protrusion_m > 0.0f &&
                             grasping.protrusion_colour_lab > 0.0f;
  PointFeatures features;
  SG_RETURN_IF_ERROR(
      segmenter.Segment(frame, &seg, keep_features ? &features : nullptr));
  result->refinement = segmenter.last_refinement();
  result->normals_axial_noise_per_m = segmenter.last_axial_noise_per_m();
  result->depth_noise = segmenter.last_noise_estimate();
  // GroupSurfels appends its diagnostics to the surfel stage's message.
  SG_RETURN_IF_ERROR(GroupSurfels(frame, options.grouping, &seg));
  result->timings = seg.timings;
  if (options.run_grasping) {
    SurfelGraspSelector selector(options.grasping);
    ScopedStageTimer timer(&result->timings, "grasping");
    SG_RETURN_IF_ERROR(selector.Select(
        frame, seg, keep_features ? &features : nullptr, &result->grasps));
    timer.Stop();
    result->grasp_message = selector.last_stats().message;
  }
  return Status::Ok();
}

void KeepFreedMemoryForReuse() {
#if defined(__GLIBC__)
  // Fixed thresholds also switch off glibc's dynamic adjustment: blocks up
  // to 512 MB come from the heap, and the heap top is returned to the OS
  // only beyond 1 GB free.
  mallopt(M_MMAP_THRESHOLD, 512 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

}  // namespace sg
