#include "algorithms/surfels/boundary_candidates.h"

#include <algorithm>
#include <cmath>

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
  const int w = frame_.width, h = frame_.height, r = radius_px_;
  const Eigen::Vector3f& p = frame_.points[labels.Index(u, v)];
  // The threshold's terms that depend only on p, hoisted out of the patch.
  const float footprint = p.z() / frame_.intrinsics.fx_px;
  const float step = depth_step_per_m2_ * p.z() * p.z();
  int n = 0;
  cand[n++] = own;
  for (int dv = -r; dv <= r; ++dv) {
    const int vv = v + dv;
    if (vv < 0 || vv >= h) continue;
    for (int du = -r; du <= r; ++du) {
      const int uu = u + du;
      if (uu < 0 || uu >= w) continue;
      const std::size_t j = labels.Index(uu, vv);
      const Label l = labels[j];
      if (l == own || l == kUnlabeled) continue;
      if (excluded != nullptr && excluded[l]) continue;
      bool known = false;
      for (int c = 0; c < n && !known; ++c) known = cand[c] == l;
      if (known) continue;
      const float t =
          std::max(adjacency_m_, patch_px_[(dv + r) * (2 * r + 1) + du + r] * footprint + step);
      if ((frame_.points[j] - p).squaredNorm() < t * t) {
        cand[n++] = l;
        if (n == kMaxCandidates) return n;
      }
    }
  }
  return n;
}

}  // namespace sg
