// The candidate surfels of a boundary point (Sec. 3.1, Eq. 8), shared by the
// annealing and the Ceres refiners. A boundary point p is a labelled pixel
// with a 4-neighbour in another surfel; its candidates are its own surfel and
// every surfel with a point q in the sigma x sigma patch around p such that
//   |q - p| < t(p, q) = max(delta_adj, d_px(p, q) * z_p / fx + step * z_p^2),
// d_px the pixel distance of q from p, step the comparator's depth step
// (ComparatorOptions::depth_step_per_m2): delta_adj raised to the local point
// spacing plus the sensor's depth step, so far, slanted surfaces keep their
// neighbours (RefinementOptions::adjacency_m).
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/core/frame.h"
#include "algorithms/core/label_image.h"
#include "algorithms/surfels/surfel_options.h"

namespace sg {

// Whether labelled pixel (u, v) of surfel l has a 4-neighbour in another
// surfel (label 0 does not count).
inline bool IsBoundaryPixel(const LabelImage& labels, int u, int v, Label l) {
  const int w = labels.width(), h = labels.height();
  auto other = [&](int uu, int vv) {
    const Label m = labels.at(uu, vv);
    return m != kUnlabeled && m != l;
  };
  return (u > 0 && other(u - 1, v)) || (u + 1 < w && other(u + 1, v)) ||
         (v > 0 && other(u, v - 1)) || (v + 1 < h && other(u, v + 1));
}

class BoundaryCandidates {
 public:
  // At most this many candidates per point (the own surfel included); the
  // patch is scanned in raster order and later surfels are dropped.
  static constexpr int kMaxCandidates = 12;

  // frame must outlive the object; sigma_px, adjacency_m and
  // depth_step_per_m2 are read from options.
  BoundaryCandidates(const Frame& frame, const SurfelOptions& options);

  // Writes the candidates of pixel (u, v), labelled own, into
  // out[0 .. return value): own first, then the other surfels in the order
  // their first qualifying point appears in the patch (raster order).
  // Unlabeled pixels and labels l with excluded[l] != 0 are skipped
  // (excluded == nullptr: none). out holds kMaxCandidates labels.
  int Find(const LabelImage& labels, int u, int v, Label own,
           const std::uint8_t* excluded, Label* out) const;

 private:
  const Frame& frame_;
  int radius_px_;
  float adjacency_m_;
  float depth_step_per_m2_;
  std::vector<float> patch_px_;  // pixel distance of each patch offset
};

}  // namespace sg
