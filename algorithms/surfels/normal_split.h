// The normal-mode split of two-pass segments (not in the paper; option
// SurfelOptions::normal_split, documented there and in paper/method_notes.md,
// "Normal-mode split"): a segment whose normals form two modes with few
// normals between them is cut into the connected pieces of each mode, so a
// surfel that leaked across a crease into another object's surface (the top
// of a stacked box and the top of the box below) becomes separate surfels
// before the fragments are absorbed. Curved surfaces (normals spread evenly
// between the modes) are left whole.
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/core/frame.h"
#include "algorithms/core/status.h"
#include "algorithms/normals/organized_normals.h"
#include "algorithms/surfels/surfel_options.h"

namespace sg {

// segments: output of TwoPassLabeling (0 = invalid, 1..*num_segments), every
// labelled pixel with a valid point and normal. Pieces of a split segment
// after the first get new labels *num_segments + 1, ... (deterministic: in
// label order, pieces in raster order of their first pixel); *num_segments
// is updated and *num_split counts the segments that were split. Does
// nothing when options.normal_split.enabled is false. Fails on sizes that
// disagree.
Status SplitSegmentsByNormals(const Frame& frame, const NormalImage& normals,
                              const SurfelOptions& options,
                              std::vector<std::uint32_t>* segments,
                              std::uint32_t* num_segments, int* num_split);

}  // namespace sg
