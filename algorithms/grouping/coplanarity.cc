#include "algorithms/grouping/coplanarity.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sg {

bool CoplanarityOptions::IsValid(std::string* why) const {
  if (!(max_normal_angle_rad >= 0.0f && max_normal_angle_rad <= 3.1415927f)) {
    *why = "coplanarity.max_normal_angle_rad must be in [0, pi]";
    return false;
  }
  if (histogram_bins < 1 || histogram_bins > 10000) {
    *why = "coplanarity.histogram_bins must be in [1, 10000]";
    return false;
  }
  if (!(histogram_range_m > 0.0f) || !std::isfinite(histogram_range_m)) {
    *why = "coplanarity.histogram_range_m must be a positive distance";
    return false;
  }
  if (!(min_intersection >= 0.0f && min_intersection <= 1.0f)) {
    *why = "coplanarity.min_intersection must be in [0, 1]";
    return false;
  }
  if (!(max_rms_increase_m >= 0.0f) || !std::isfinite(max_rms_increase_m)) {
    *why = "coplanarity.max_rms_increase_m must be a finite distance >= 0";
    return false;
  }
  if (!(occluder_margin_m >= 0.0f) || !std::isfinite(occluder_margin_m)) {
    *why = "coplanarity.occluder_margin_m must be a finite distance >= 0";
    return false;
  }
  if (!(max_centroid_distance_m >= 0.0f) ||
      !std::isfinite(max_centroid_distance_m)) {
    *why = "coplanarity.max_centroid_distance_m must be a finite distance >= 0";
    return false;
  }
  return true;
}

namespace {

std::vector<float> DistanceHistogram(const SurfelGeometry& s,
                                     const PlaneFit& plane,
                                     const CoplanarityOptions& o) {
  std::vector<float> h(o.histogram_bins, 0.0f);
  const float scale = o.histogram_bins / (2.0f * o.histogram_range_m);
  for (const Eigen::Vector3f& p : s.points_m) {
    const float t = (plane.SignedDistance(p) + o.histogram_range_m) * scale;
    if (t < 0.0f || t >= o.histogram_bins) continue;
    h[static_cast<int>(t)] += 1.0f;
  }
  for (float& x : h) x /= s.points_m.size();
  return h;
}

}  // namespace

CoplanarityResult TestCoplanarity(const SurfelGeometry& a,
                                  const SurfelGeometry& b,
                                  const CoplanarityOptions& options) {
  CoplanarityResult r;
  if (!a.has_plane || !b.has_plane) return r;
  const float cos_angle =
      std::clamp(a.mean_normal.dot(b.mean_normal), -1.0f, 1.0f);
  r.normal_angle_rad = std::acos(cos_angle);
  if (r.normal_angle_rad > options.max_normal_angle_rad) return r;
  // Union in a fixed order (smaller id first) so the fit is symmetric.
  const SurfelGeometry& first = a.id <= b.id ? a : b;
  const SurfelGeometry& second = a.id <= b.id ? b : a;
  // At most ~1024 points of each (an even stride) bound the cost of the
  // fit; the histograms below use every point.
  std::vector<Eigen::Vector3f> all;
  for (const SurfelGeometry* s : {&first, &second}) {
    const std::size_t stride =
        std::max<std::size_t>(1, s->points_m.size() / 1024);
    for (std::size_t i = 0; i < s->points_m.size(); i += stride) {
      all.push_back(s->points_m[i]);
    }
  }
  if (!FitPlane(all, &r.combined).ok()) return r;
  const std::vector<float> ha = DistanceHistogram(a, r.combined, options);
  const std::vector<float> hb = DistanceHistogram(b, r.combined, options);
  for (int i = 0; i < options.histogram_bins; ++i) {
    r.intersection += std::min(ha[i], hb[i]);
  }
  r.rms_increase_m = r.combined.rms_m - std::max(a.plane_rms_m, b.plane_rms_m);
  r.centroid_distance_m = std::max(std::abs(a.SignedDistance(b.centroid_m)),
                                   std::abs(b.SignedDistance(a.centroid_m)));
  r.coplanar = r.intersection >= options.min_intersection &&
               r.rms_increase_m <= options.max_rms_increase_m &&
               (options.max_centroid_distance_m <= 0.0f ||
                r.centroid_distance_m <= options.max_centroid_distance_m);
  return r;
}

}  // namespace sg
