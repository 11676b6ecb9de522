// Perceptual grouping of surfels into object hypotheses (Sec. 3.2): the
// surfel adjacency graph is reduced greedily. Every edge whose pair passes
// the convexity test (Fig. 4A-D) is contracted; edges that fail are the
// "cuts" of Fig. 3. Then surfels that have no convex relation with any
// surfel and are not adjacent are merged when co-planar (Fig. 4E-H). The
// contractions use union-find, so the result does not depend on the order
// of the edges. Finally the support plane and the background are marked
// (support_plane.h).
#pragma once

#include <cstddef>
#include <string>

#include "algorithms/core/frame.h"
#include "algorithms/core/results.h"
#include "algorithms/core/status.h"
#include "algorithms/grouping/adjacency_graph.h"
#include "algorithms/grouping/container_rim.h"
#include "algorithms/grouping/convexity.h"
#include "algorithms/grouping/coplanarity.h"
#include "algorithms/grouping/support_plane.h"

namespace sg {

struct GroupingOptions {
  AdjacencyOptions adjacency;  // delta_adj
  ConvexityOptions convexity;  // N lines, d_p < 0 (+ tolerance)
  CoplanarityOptions coplanarity;
  SupportOptions support;
  // Open containers (not in the paper, off by default): the inside of a
  // bowl, pot or cup joins its outer wall through the rim the outer wall's
  // outline traces in front of it (container_rim.h). Runs after the support
  // plane is found, on the hypotheses of the paper's passes.
  ContainerOptions container;
  // The co-planarity pass of Sec. 3.2 (off: convexity merging only).
  bool use_coplanarity = true;
  // Points per surfel used by the tests (an even raster stride keeps the
  // surfel's extent); 0 = all. Bounds the cost of large surfels (the table).
  std::size_t max_points_per_surfel = 1024;
  // Surfels with fewer valid points have too unstable a plane to take part
  // in the tests; each joins the hypothesis of the neighbour it shares the
  // longest boundary with (0 = every surfel is tested).
  std::size_t min_surfel_points = 100;

  bool IsValid(std::string* why) const;
};

// Reads result->surfel_labels (aligned with frame) and result->surfels (one
// Surfel per label, e.g. from ComputeSurfelStats; only id and mean_normal are
// used, the geometry comes from the frame), and writes result->object_labels
// (0 where surfel_labels is 0), result->objects (labels 1..M in raster order
// of their first pixel), a "grouping" stage timing and a diagnostic line in
// result->message. Fails with a Status on bad options, sizes that disagree,
// a frame without valid points, or no surfels.
Status GroupSurfels(const Frame& frame, const GroupingOptions& options,
                    SegmentationResult* result);

}  // namespace sg
