#include "algorithms/grouping/container_rim.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>

namespace sg {

bool ContainerOptions::IsValid(std::string* why) const {
  auto distance = [](float v) { return v >= 0.0f && std::isfinite(v); };
  if (window_radius_px < 1 || window_radius_px > 10) {
    *why = "container.window_radius_px must be in [1, 10]";
    return false;
  }
  if (!distance(occlusion_margin_m) || !distance(max_rim_rms_m) ||
      !distance(max_rim_height_sd_m) || !distance(radius_margin_m) ||
      !distance(height_margin_m)) {
    *why = "container: margins and tolerances must be finite distances >= 0";
    return false;
  }
  if (min_rim_pixels < 3) {
    *why = "container.min_rim_pixels must be >= 3";
    return false;
  }
  if (!(min_radius_m > 0.0f && max_radius_m >= min_radius_m) ||
      !std::isfinite(max_radius_m)) {
    *why = "container: need 0 < min_radius_m <= max_radius_m (finite)";
    return false;
  }
  if (!(min_wall_angle_rad >= 0.0f && min_wall_angle_rad <= 1.5707964f)) {
    *why = "container.min_wall_angle_rad must be in [0, pi/2]";
    return false;
  }
  if (!(min_arc_angle_rad >= 0.0f && min_arc_angle_rad <= 6.2831855f)) {
    *why = "container.min_arc_angle_rad must be in [0, 2 pi]";
    return false;
  }
  if (!(min_inside_fraction >= 0.0f && min_inside_fraction <= 1.0f)) {
    *why = "container.min_inside_fraction must be in [0, 1]";
    return false;
  }
  return true;
}

namespace {

using PairKey = std::uint64_t;  // near label << 32 | far label

// For every boundary pixel of a wall N (Surfel::boundary), the eligible
// surfels F seen within the window behind it (farther by the margin along
// the ray): the rim pixels of N per (N, F), in N's boundary order.
std::map<PairKey, std::vector<std::uint32_t>> RimContacts(
    const Frame& frame, const LabelImage& labels,
    const std::vector<Surfel>& surfels, const std::vector<int>& index_of,
    const std::vector<char>& eligible, const std::vector<char>& wall,
    const ContainerOptions& o) {
  std::map<PairKey, std::vector<std::uint32_t>> rims;
  const int w = frame.width, h = frame.height, r = o.window_radius_px;
  const std::vector<Label>& lab = labels.data();
  std::vector<Label> seen;
  for (std::size_t k = 0; k < surfels.size(); ++k) {
    if (!wall[k]) continue;
    const Label n = surfels[k].id;
    for (std::uint32_t i : surfels[k].boundary) {
      if (!Frame::IsValidPoint(frame.points[i])) continue;
      const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
      const float range = frame.points[i].norm();
      seen.clear();
      for (int y = std::max(0, v - r); y <= std::min(h - 1, v + r); ++y) {
        for (int x = std::max(0, u - r); x <= std::min(w - 1, u + r); ++x) {
          const std::size_t j = static_cast<std::size_t>(y) * w + x;
          const Label f = lab[j];
          if (f == n || f == kUnlabeled || f >= index_of.size() ||
              index_of[f] < 0 || !eligible[index_of[f]] ||
              std::find(seen.begin(), seen.end(), f) != seen.end() ||
              !Frame::IsValidPoint(frame.points[j]) ||
              frame.points[j].norm() < range + o.occlusion_margin_m) {
            continue;
          }
          seen.push_back(f);
          rims[(PairKey{n} << 32) | f].push_back(i);
        }
      }
    }
  }
  return rims;
}

// The rim circle in the support plane's 2D coordinates.
struct Rim {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius_m = 0.0, mean_height_m = 0.0;
  bool ok = false;
};

struct PlaneFrame {
  Eigen::Vector3f origin, e1, e2;
  const PlaneFit* plane;
  Eigen::Vector2d Project(const Eigen::Vector3f& p) const {
    const Eigen::Vector3f d = p - origin;
    return {d.dot(e1), d.dot(e2)};
  }
};

// Algebraic (Kasa) circle fit of the rim points and the shape checks of
// test 2 (container_rim.h).
Rim FitRim(const Frame& frame, const std::vector<std::uint32_t>& pixels,
           const PlaneFrame& pf, const ContainerOptions& o) {
  Rim rim;
  std::vector<Eigen::Vector2d> xy;
  double hs = 0.0, hs2 = 0.0;
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::uint32_t i : pixels) {
    const Eigen::Vector2d q = pf.Project(frame.points[i]);
    const double hgt = pf.plane->SignedDistance(frame.points[i]);
    hs += hgt;
    hs2 += hgt * hgt;
    xy.push_back(q);
    const Eigen::Vector3d row(q.x(), q.y(), 1.0);
    a += row * row.transpose();
    b -= row * q.squaredNorm();
  }
  const double n = static_cast<double>(xy.size());
  rim.mean_height_m = hs / n;
  const double sd =
      std::sqrt(std::max(0.0, hs2 / n - rim.mean_height_m * rim.mean_height_m));
  if (sd > o.max_rim_height_sd_m) return rim;
  const Eigen::Vector3d def = a.colPivHouseholderQr().solve(b);
  rim.centre = Eigen::Vector2d(-def.x() / 2, -def.y() / 2);
  const double r2 = rim.centre.squaredNorm() - def.z();
  if (!(r2 > 0.0) || !std::isfinite(r2)) return rim;
  rim.radius_m = std::sqrt(r2);
  if (rim.radius_m < o.min_radius_m || rim.radius_m > o.max_radius_m)
    return rim;
  double res2 = 0.0;
  std::vector<double> angles;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& q : xy) {
    const Eigen::Vector2d d = q - rim.centre;
    res2 += std::pow(d.norm() - rim.radius_m, 2);
    angles.push_back(std::atan2(d.y(), d.x()));
    mean += q / n;
  }
  if (std::sqrt(res2 / n) > o.max_rim_rms_m) return rim;
  // Arc seen: 2 pi minus the largest gap between consecutive angles.
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2 * std::numbers::pi - angles.back();
  for (std::size_t k = 1; k < angles.size(); ++k)
    gap = std::max(gap, angles[k] - angles[k - 1]);
  if (2 * std::numbers::pi - gap < o.min_arc_angle_rad) return rim;
  // The near rim bulges towards the camera: its points are nearer to the
  // camera's foot on the plane than the centre is.
  const Eigen::Vector2d camera = pf.Project(Eigen::Vector3f::Zero());
  rim.ok = (camera - mean).norm() < (camera - rim.centre).norm();
  return rim;
}

bool InsideRim(const SurfelGeometry& f, const Rim& rim, const PlaneFrame& pf,
               const ContainerOptions& o) {
  if (f.points_m.empty()) return false;
  std::size_t inside = 0;
  const double rmax = rim.radius_m + o.radius_margin_m;
  const double hmax = rim.mean_height_m + o.height_margin_m;
  for (const Eigen::Vector3f& p : f.points_m) {
    if ((pf.Project(p) - rim.centre).norm() <= rmax &&
        pf.plane->SignedDistance(p) <= hmax) {
      ++inside;
    }
  }
  return inside >= o.min_inside_fraction * f.points_m.size();
}

}  // namespace

std::vector<ContainerPair> FindContainerPairs(
    const Frame& frame, const LabelImage& labels,
    const std::vector<Surfel>& surfels,
    const std::vector<SurfelGeometry>& geometry,
    const std::vector<int>& index_of, const std::vector<char>& eligible,
    const std::vector<int>& group_of, const PlaneFit& support,
    const ContainerOptions& options) {
  std::vector<ContainerPair> out;
  PlaneFrame pf;
  pf.plane = &support;
  pf.origin = support.centroid_m;
  const Eigen::Vector3f n = support.normal.normalized();
  const Eigen::Vector3f any = std::abs(n.x()) < 0.9f ? Eigen::Vector3f::UnitX()
                                                     : Eigen::Vector3f::UnitY();
  pf.e1 = n.cross(any).normalized();
  pf.e2 = n.cross(pf.e1);
  // Walls (test 0): mean normal at least min_wall_angle_rad from n.
  std::vector<char> wall(geometry.size(), 0);
  const float max_cos = std::cos(options.min_wall_angle_rad);
  for (std::size_t k = 0; k < geometry.size(); ++k) {
    wall[k] = eligible[k] &&
              std::abs(geometry[k].mean_normal.normalized().dot(n)) <= max_cos;
  }
  const auto rims =
      RimContacts(frame, labels, surfels, index_of, eligible, wall, options);
  const std::size_t min_px = static_cast<std::size_t>(options.min_rim_pixels);
  // Pairs are ordered by N: each N's whole near rim (its contacts with every
  // F behind it) is fitted first, the rim of each single pair as fallback.
  for (auto it = rims.begin(); it != rims.end();) {
    const PairKey near_label = it->first >> 32;
    auto end = it;
    std::vector<std::uint32_t> all;
    for (; end != rims.end() && (end->first >> 32) == near_label; ++end)
      all.insert(all.end(), end->second.begin(), end->second.end());
    const int near = index_of[near_label];
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    const Rim whole = FitRim(frame, all, pf, options);
    for (; it != end; ++it) {
      const int far = index_of[it->first & 0xffffffffu];
      if (it->second.size() < min_px || group_of[near] == group_of[far])
        continue;
      bool inside = whole.ok && InsideRim(geometry[far], whole, pf, options);
      if (!inside) {
        const Rim own = FitRim(frame, it->second, pf, options);
        inside = own.ok && InsideRim(geometry[far], own, pf, options);
      }
      if (inside) out.push_back({near, far});
    }
  }
  return out;
}

}  // namespace sg
