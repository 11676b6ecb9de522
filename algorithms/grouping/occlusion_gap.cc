#include "algorithms/grouping/occlusion_gap.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace sg {

std::vector<std::vector<std::uint32_t>> LabelBoundaries(
    const LabelImage& labels) {
  std::vector<std::vector<std::uint32_t>> out(labels.MaxLabel() + 1);
  const int w = labels.width(), h = labels.height();
  const Label* d = labels.data().data();
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const Label l = d[i];
      if (l == kUnlabeled) continue;
      const bool edge =
          (u > 0 && d[i - 1] != l) || (u + 1 < w && d[i + 1] != l) ||
          (v > 0 && d[i - w] != l) || (v + 1 < h && d[i + w] != l);
      if (edge) out[l].push_back(static_cast<std::uint32_t>(i));
    }
  }
  return out;
}

namespace {

// Walks the image line from (u0, v0) to (u1, v1); false as soon as a pixel
// outside the groups ga and gb shows a point that is not in front of the plane.
bool LineOccluded(const Frame& frame, const LabelImage& labels,
                  const std::vector<int>& group_of, int ga, int gb, int u0,
                  int v0, int u1, int v1, const PlaneFit& plane,
                  float margin_m) {
  const int steps = std::max(std::abs(u1 - u0), std::abs(v1 - v0));
  int nearer = 0;
  for (int s = 1; s < steps; ++s) {
    const int u =
        u0 +
        static_cast<int>(std::lround(static_cast<double>(u1 - u0) * s / steps));
    const int v =
        v0 +
        static_cast<int>(std::lround(static_cast<double>(v1 - v0) * s / steps));
    const std::size_t i = labels.Index(u, v);
    const int g = group_of[labels.data()[i]];
    if (g >= 0 && (g == ga || g == gb)) continue;
    if (!frame.IsValid(i)) continue;  // shadow at a depth edge
    const Eigen::Vector3f& p = frame.points[i];
    const float range = p.norm();
    const float cos_ray = plane.normal.dot(p) / range;
    // The plane's depth along this pixel's ray; a ray parallel to the plane
    // never meets it (nothing can be in front of it there).
    if (std::abs(cos_ray) < 1e-3f) return false;
    const float plane_range = -plane.offset_m / cos_ray;
    if (!(range <= plane_range - margin_m)) return false;
    ++nearer;
  }
  return nearer > 0;
}

}  // namespace

bool GapIsOccluded(const Frame& frame, const LabelImage& labels,
                   const std::vector<int>& group_of, Label a, Label b,
                   const std::vector<std::uint32_t>& boundary_a,
                   const std::vector<std::uint32_t>& boundary_b,
                   const PlaneFit& plane, float margin_m) {
  if (boundary_a.empty() || boundary_b.empty()) return false;
  const int w = labels.width();
  const std::size_t stride_a =
      std::max<std::size_t>(1, boundary_a.size() / 256);
  const std::size_t stride_b =
      std::max<std::size_t>(1, boundary_b.size() / 256);
  long best = std::numeric_limits<long>::max();
  std::uint32_t pa = 0, pb = 0;
  for (std::size_t x = 0; x < boundary_a.size(); x += stride_a) {
    const long ua = boundary_a[x] % w, va = boundary_a[x] / w;
    for (std::size_t y = 0; y < boundary_b.size(); y += stride_b) {
      const long du = ua - static_cast<long>(boundary_b[y] % w);
      const long dv = va - static_cast<long>(boundary_b[y] / w);
      if (du * du + dv * dv < best) {
        best = du * du + dv * dv;
        pa = boundary_a[x];
        pb = boundary_b[y];
      }
    }
  }
  const int ga = group_of[a], gb = group_of[b];
  if (!LineOccluded(frame, labels, group_of, ga, gb, pa % w, pa / w, pb % w,
                    pb / w, plane, margin_m)) {
    return false;
  }
  // Pixel centroids of the two surfels' boundaries (their outlines).
  const auto centre = [w](const std::vector<std::uint32_t>& px, int* u,
                          int* v) {
    double su = 0, sv = 0;
    for (std::uint32_t i : px) su += i % w, sv += i / w;
    *u = static_cast<int>(std::lround(su / px.size()));
    *v = static_cast<int>(std::lround(sv / px.size()));
  };
  int ua, va, ub, vb;
  centre(boundary_a, &ua, &va);
  centre(boundary_b, &ub, &vb);
  return LineOccluded(frame, labels, group_of, ga, gb, ua, va, ub, vb, plane,
                      margin_m);
}

}  // namespace sg
