// `quickshift`: Quick shift superpixels (Vedaldi & Soatto, ECCV 2008; the
// paper's [36]) as a Segmenter, a thin adapter to VLFeat's vl_quickshift.
// Quick shift links each pixel to its nearest neighbour of higher Parzen
// density within max_dist (in the joint space (u, v, ratio * features));
// the segments are the trees of that forest. When num_segments > 0 the
// segments come from quick shift's full hierarchy instead (VLFeat's
// documented use of the forest as a hierarchy): each root of the forest is
// linked to its nearest pixel of higher density anywhere in the image
// (tau = infinity, one tree), and the longest links are cut until
// num_segments segments of valid pixels remain. That is the knob the
// Fig. 6 sweep turns; the count is met exactly unless the frame has fewer
// valid pixels. Writes surfel_labels only (invalid pixels 0).
#pragma once

#include <cstdint>
#include <string>

#include "algorithms/core/results.h"
#include "baselines/superpixel_common.h"

namespace sg::baselines {

struct QuickshiftOptions {
  // Weight of the feature channels against the pixel coordinates
  // (vl_quickseg's `ratio`, VLFeat tutorial value 0.5; larger: colour
  // matters more). The features are Lab (+ geometry), see FeatureImageOptions.
  double ratio = 0.5;
  // sigma of the Parzen window, pixels in the joint space (vl_quickseg's
  // `kernelsize`, VLFeat tutorial value 2).
  double kernel_size = 2.0;
  // tau, the longest link of the forest in the joint space (vl_quickseg's
  // `maxdist`, VLFeat tutorial value 10); it also bounds the search window.
  double max_dist = 10.0;
  // > 0: this many segments, cut from the full hierarchy (max_dist then
  // only sizes VLFeat's first search window); 0: the trees of the forest
  // at max_dist, however many there are.
  int num_segments = 0;
  // Quick shift links a pixel only to a neighbour of strictly higher
  // density, so a uniform region (a synthetic scene, a saturated patch)
  // makes every pixel a root. As scikit-image does, ties are broken by a
  // tiny seeded perturbation: uniform noise of this amplitude (feature
  // units, after `ratio`; 0 = off) is added to the features VLFeat sees.
  double tie_break_noise = 1e-3;
  std::uint64_t seed = 0;  // of that noise; same seed -> same segments
  FeatureImageOptions features;  // Lab, or Lab + depth + normals

  bool IsValid(std::string* why) const;
};

class QuickshiftSegmenter : public Segmenter {
 public:
  explicit QuickshiftSegmenter(QuickshiftOptions options = {})
      : options_(options) {}
  std::string name() const override { return "quickshift"; }
  // kInvalidArgument: invalid options or an unorganized frame;
  // kFailedPrecondition: no valid point, or more than 65535 segments.
  Status Segment(const Frame& frame, SegmentationResult* result) override;

 private:
  QuickshiftOptions options_;
};

}  // namespace sg::baselines
