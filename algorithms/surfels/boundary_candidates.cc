#include "algorithms/surfels/boundary_candidates.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace sg {

BoundaryCandidates::BoundaryCandidates(const Frame& frame, const SurfelOptions& options)
    : frame_(frame),
      radius_px_(options.sigma_px / 2),
      adjacency_m_(options.refinement.adjacency_m),
      depth_step_per_m2_(options.comparator.depth_step_per_m2) {
  const int r = radius_px_;
  for (int dv = -r; dv <= r; ++dv)
    for (int du = -r; du <= r; ++du) patch_px_.push_back(std::hypot(du, dv));
}

int BoundaryCandidates::Find(const LabelImage& labels, int u, int v, Label own,
                             const std::uint8_t* excluded, Label* cand) const {
  const int w = frame_.width, h = frame_.height, r = radius_px_, side = 2 * r + 1;
  const std::size_t centre = labels.Index(u, v);
  const Eigen::Vector3f& p = frame_.points[centre];
  // The threshold's terms that depend only on p, hoisted out of the patch.
  const float footprint = p.z() / frame_.intrinsics.fx_px;
  const float step = depth_step_per_m2_ * p.z() * p.z();
  // The patch clipped to the image once (not per pixel), scanned row by row
  // through pointers: same pixels, same raster order as a per-pixel bounds
  // test. Most patch pixels carry own or no label and cost two compares.
  const int du0 = std::max(-r, -u), du1 = std::min(r, w - 1 - u);
  const int dv0 = std::max(-r, -v), dv1 = std::min(r, h - 1 - v);
  const Label* lab = labels.data().data();
  int n = 0;
  cand[n++] = own;
  // Labels below 64 already among the candidates, as bits: one test instead
  // of a loop over the candidates for each patch pixel of another surfel
  // (larger labels take the loop).
  std::uint64_t known_bits = 0;
  for (int dv = dv0; dv <= dv1; ++dv) {
    const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(centre) + std::ptrdiff_t{dv} * w;
    const float* dist_px = &patch_px_[(dv + r) * side + r];
    for (int du = du0; du <= du1; ++du) {
      const Label l = lab[row + du];
      if (l == own || l == kUnlabeled) continue;
      if (excluded != nullptr && excluded[l]) continue;
      if (l < 64) {
        if ((known_bits >> l) & 1u) continue;
      } else {
        bool known = false;
        for (int c = 1; c < n && !known; ++c) known = cand[c] == l;
        if (known) continue;
      }
      const float t = std::max(adjacency_m_, dist_px[du] * footprint + step);
      if ((frame_.points[row + du] - p).squaredNorm() < t * t) {
        cand[n++] = l;
        if (l < 64) known_bits |= std::uint64_t{1} << l;
        if (n == kMaxCandidates) return n;
      }
    }
  }
  return n;
}

}  // namespace sg
