#include "algorithms/surfels/surfel_segmenter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "algorithms/surfels/fragments.h"
#include "algorithms/surfels/normal_split.h"
#include "algorithms/surfels/surfel_builder.h"
#include "algorithms/surfels/two_pass_labeling.h"

namespace sg {
namespace {

// Whether any pixel has a valid point (Frame::CountValid() > 0, stopping at
// the first one instead of counting the frame).
bool AnyValidPoint(const Frame& frame) {
  return std::any_of(frame.points.begin(), frame.points.end(),
                     [](const Eigen::Vector3f& p) { return Frame::IsValidPoint(p); });
}
bool AnyValidNormal(const NormalImage& normals) {
  return std::any_of(normals.normals.begin(), normals.normals.end(),
                     [](const Eigen::Vector3f& n) { return std::isfinite(n.x()); });
}

}  // namespace

Status SegmentSurfels(const Frame& frame, const SurfelOptions& options,
                      SurfelStageOutput* out, const RefinementObserver& observer) {
  std::string why;
  if (!options.IsValid(&why)) return InvalidArgumentError("surfel options: " + why);
  if (!frame.IsConsistent() || frame.size() == 0) {
    return InvalidArgumentError("surfels: frame '" + frame.id +
                                "' is empty or its sizes disagree");
  }
  if (frame.width < 2 || frame.height < 2) {
    return InvalidArgumentError("surfels: frame '" + frame.id + "' is not organized (" +
                                std::to_string(frame.width) + " x " +
                                std::to_string(frame.height) +
                                "); surfels need an image grid");
  }
  if (!frame.intrinsics.IsValid()) {
    return InvalidArgumentError("surfels: frame '" + frame.id + "' has invalid intrinsics");
  }
  if (!AnyValidPoint(frame)) {
    return FailedPreconditionError("surfels: frame '" + frame.id + "' has no valid point");
  }
  *out = SurfelStageOutput{};
  {
    ScopedStageTimer timer(&out->timings, "normals");
    SG_RETURN_IF_ERROR(EstimateOrganizedNormals(frame, options.normals, &out->normals));
  }
  if (!AnyValidNormal(out->normals)) {
    return FailedPreconditionError("surfels: frame '" + frame.id +
                                   "' has no pixel with a valid normal");
  }
  // Features and the two-pass labelling in one pass over the rows (each row
  // labelled while its points and features are in cache); it appends the
  // "features" and "two_pass" timings.
  std::vector<std::uint32_t> segments;
  SG_RETURN_IF_ERROR(ComputeFeaturesAndTwoPass(frame, out->normals, options.sigma_px,
                                               options.comparator, &out->features, &segments,
                                               &out->two_pass_segments, &out->timings));
  {
    // The optional normal-mode split is timed with the fragments it feeds.
    ScopedStageTimer timer(&out->timings, "fragments");
    int num_split = 0;
    SG_RETURN_IF_ERROR(SplitSegmentsByNormals(frame, out->normals, options, &segments,
                                              &out->two_pass_segments, &num_split));
    out->split_segments = num_split;
    SG_RETURN_IF_ERROR(AbsorbFragments(frame, out->features, options, segments,
                                       out->two_pass_segments, &out->initial_labels));
  }
  out->labels = out->initial_labels;
  {
    ScopedStageTimer timer(&out->timings, "refinement");
    const RefinementInput input{&frame, &out->normals, &out->features, &options};
    SG_RETURN_IF_ERROR(MakeSurfelRefiner(options.refinement.method)
                           ->Refine(input, &out->labels, &out->refinement, observer));
  }
  {
    ScopedStageTimer timer(&out->timings, "surfel_records");
    BuildSurfels(frame, out->normals, out->features, out->labels, &out->surfels);
  }
  return Status::Ok();
}

Status SurfelSegmenter::Segment(const Frame& frame, SegmentationResult* result) {
  return Segment(frame, result, nullptr);
}

Status SurfelSegmenter::Segment(const Frame& frame, SegmentationResult* result,
                                PointFeatures* features) {
  SurfelStageOutput out;
  Status status = SegmentSurfels(frame, options_, &out);
  if (!status.ok()) return status;
  result->surfel_labels = std::move(out.labels);
  result->surfels = std::move(out.surfels);
  result->timings.insert(result->timings.end(), out.timings.begin(), out.timings.end());
  char message[256];
  std::snprintf(message, sizeof(message),
                "surfels: %u two-pass segments, %d initial surfels, %zu surfels; "
                "refinement %s: %d iterations (%d kept), C %.4f -> %.4f, %s%s",
                // AbsorbFragments numbers its surfels 1..K, each present.
                out.two_pass_segments, static_cast<int>(out.initial_labels.MaxLabel()),
                result->surfels.size(), out.refinement.refiner.c_str(),
                out.refinement.iterations, out.refinement.accepted,
                out.refinement.initial_cost, out.refinement.final_cost,
                out.refinement.termination.c_str(),
                out.refinement.diagnostics.empty() ? "" : "; see refinement diagnostics");
  result->message = message;
  // The noise window's coefficient (only when the window is on, so the
  // default message is unchanged).
  if (out.normals.axial_noise_per_m > 0 || out.normals.noise_estimate) {
    const auto& e = out.normals.noise_estimate;
    std::snprintf(message, sizeof(message), "; normals: noise window with axial noise %.3e /m (%s)",
                  out.normals.axial_noise_per_m,
                  !e ? "normals.axial_noise_per_m"
                     : (e->ok ? "estimated on this frame"
                              : "no estimate on this frame: normals.axial_noise_per_m"));
    result->message += message;
  }
  last_axial_noise_per_m_ = out.normals.axial_noise_per_m;
  last_noise_estimate_ = std::move(out.normals.noise_estimate);
  last_refinement_ = std::move(out.refinement);
  if (features != nullptr) *features = std::move(out.features);
  return Status::Ok();
}

}  // namespace sg
