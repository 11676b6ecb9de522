// Not in the paper (GraspOptions::grasp_object_outline): grasp an object
// hypothesis on its outline, the boundary of the union of its surfels,
// instead of on each surfel's boundary. A top-down pinch grasp closes on
// the object's silhouette; on a fragmented object (a flat Cornell object
// the surfel stage cut into pieces) the chords of a fragment run along the
// fragment, not across the object. See paper/method_notes.md ("Session 5").
#pragma once

#include <vector>

#include "algorithms/core/frame.h"
#include "algorithms/core/results.h"
#include "algorithms/core/status.h"

namespace sg {

// For every object of `objects` with more than one surfel: adds to `seg`
// one surfel holding the union of the object's surfels' pixels (id
// MaxLabel + 1, + 2, ...; relabelled in seg->surfel_labels, so the shape
// descriptor sees the whole object as "inside"), and makes it the object's
// only surfel. Its centroid, mean normal (towards the camera), plane, Lab
// and beta are the pixel-weighted means of the members'; its boundary is
// the union's own (IsSurfelBoundaryPixel in the relabelled image, as
// BuildSurfels makes it): no pixel between two members. The members stay
// in seg->surfels without pixels in the label image. Objects whose surfels
// are missing from `seg` are left as they are (the caller reports them).
// Error: more surfels than the Label range holds.
Status MergeObjectSurfels(const Frame& frame,
                          std::vector<ObjectHypothesis>* objects,
                          SegmentationResult* seg);

}  // namespace sg
