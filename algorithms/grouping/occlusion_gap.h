// Occluded parts (not in the paper; CoplanarityOptions::occluded_parts,
// paper/method_notes.md "Sec. 3.2 Grouping"): whether the image gap
// between two surfels is covered by something nearer to the camera, i.e.
// the two are seen as separate parts of one surface only because an
// occluder stands in front of it (a box behind a thinner box, OSD
// "occluded objects"). Two boxes of equal height side by side fail it:
// the table is seen between them, behind the plane of their tops.
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/core/frame.h"
#include "algorithms/core/label_image.h"
#include "algorithms/grouping/plane_fit.h"

namespace sg {

// The image boundary pixels (a 4-neighbour of another label, 0 included)
// of every label of `labels`, indexed by label, in raster order.
std::vector<std::vector<std::uint32_t>> LabelBoundaries(
    const LabelImage& labels);

// True when both image lines between surfels a and b — the one joining
// their closest boundary pixels and the one joining the centroids of their
// outlines — cross, outside the hypotheses of a and b (group_of: group of
// each surfel label, -1 for none, e.g. label 0), only pixels without a valid
// point or pixels whose point is at least `margin_m` nearer to the camera than
// `plane` (the surfels' combined plane) along the pixel's ray, and at least one
// such nearer pixel. `boundary_*` from LabelBoundaries; at most ~256
// pixels of each take part in the closest-pair search (an even stride).
bool GapIsOccluded(const Frame& frame, const LabelImage& labels,
                   const std::vector<int>& group_of, Label a, Label b,
                   const std::vector<std::uint32_t>& boundary_a,
                   const std::vector<std::uint32_t>& boundary_b,
                   const PlaneFit& plane, float margin_m);

}  // namespace sg
