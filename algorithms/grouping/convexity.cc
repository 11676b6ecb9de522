#include "algorithms/grouping/convexity.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "algorithms/grouping/plane_fit.h"

namespace sg {

bool ConvexityOptions::IsValid(std::string* why) const {
  if (num_lines < 1 || num_lines > 100) {
    *why = "convexity.num_lines must be in [1, 100]";
    return false;
  }
  if (!(tolerance_m >= 0.0f) || !std::isfinite(tolerance_m)) {
    *why = "convexity.tolerance_m must be a finite distance >= 0";
    return false;
  }
  if (!(outlier_fraction >= 0.0f && outlier_fraction < 0.5f)) {
    *why = "convexity.outlier_fraction must be in [0, 0.5)";
    return false;
  }
  if (!(min_section_plane_width_m >= 0.0f) ||
      !std::isfinite(min_section_plane_width_m)) {
    *why = "convexity.min_section_plane_width_m must be a finite distance >= 0";
    return false;
  }
  if (!(min_crease_angle_rad >= 0.0f && min_crease_angle_rad <= 1.5707964f)) {
    *why = "convexity.min_crease_angle_rad must be in [0, pi/2]";
    return false;
  }
  if (!(tangent_band_m > 0.0f) || !std::isfinite(tangent_band_m)) {
    *why = "convexity.tangent_band_m must be a finite distance > 0";
    return false;
  }
  if (!(tangent_tolerance_m >= 0.0f) || !std::isfinite(tangent_tolerance_m)) {
    *why = "convexity.tangent_tolerance_m must be a finite distance >= 0";
    return false;
  }
  if (!(max_tangent_angle_rad >= 0.0f && max_tangent_angle_rad <= 1.5707964f)) {
    *why = "convexity.max_tangent_angle_rad must be in [0, pi/2]";
    return false;
  }
  if (!(min_section_length_m >= 0.0f) || !std::isfinite(min_section_length_m)) {
    *why = "convexity.min_section_length_m must be a finite distance >= 0";
    return false;
  }
  return true;
}

const char* ShapeRelationName(ShapeRelation relation) {
  switch (relation) {
    case ShapeRelation::kConvex:
      return "convex";
    case ShapeRelation::kFlat:
      return "flat";
    case ShapeRelation::kConcave:
      return "concave";
    case ShapeRelation::kUndetermined:
      return "undetermined";
  }
  return "?";
}

namespace {

// Main direction of the shared boundary: the line where the two planes meet
// when they fold (crease_sections), else the principal axis of its points;
// without enough of them, the crease again.
Eigen::Vector3f BoundaryDirection(const SurfelGeometry& k,
                                  const SurfelGeometry& j,
                                  std::span<const Eigen::Vector3f> contacts,
                                  const ConvexityOptions& options) {
  const Eigen::Vector3f crease = k.normal.cross(j.normal);
  // |n_k x n_j| is the sine of the angle between the planes (a fold of a
  // or 180 - a: the same planes).
  if (options.crease_sections && crease.norm() > 1e-3f &&
      crease.norm() >=
          std::sin(std::min(options.min_crease_angle_rad, 1.5707963f))) {
    return crease.normalized();
  }
  if (contacts.size() >= 2) {
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (const Eigen::Vector3f& p : contacts) mean += p;
    mean /= contacts.size();
    Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
    for (const Eigen::Vector3f& p : contacts) {
      cov += (p - mean) * (p - mean).transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eig(cov);
    if (eig.eigenvalues()(2) > 0.0f) return eig.eigenvectors().col(2);
  }
  if (crease.norm() > 1e-3f) return crease.normalized();
  const Eigen::Vector3f across =
      (k.normal + j.normal).cross(j.centroid_m - k.centroid_m);
  if (across.norm() > 1e-9f) return across.normalized();
  return Eigen::Vector3f::UnitX();
}

struct Sections {
  Eigen::Vector3f dir;
  float start = 0.0f, length = 0.0f;
  int count = 1;
  bool restricted = false;  // only points within [start, start + length]

  // Section of p, or -1 when outside the shared boundary's extent.
  int Of(const Eigen::Vector3f& p) const {
    if (!restricted) return 0;
    const float t = (dir.dot(p) - start) / length;
    if (t < 0.0f || t > 1.0f) return -1;
    return std::min(count - 1, static_cast<int>(t * count));
  }
};

Sections MakeSections(const SurfelGeometry& k, const SurfelGeometry& j,
                      std::span<const Eigen::Vector3f> contacts,
                      const ConvexityOptions& options) {
  Sections s;
  s.dir = BoundaryDirection(k, j, contacts, options);
  if (contacts.size() < 2) return s;
  float lo = std::numeric_limits<float>::max(), hi = -lo;
  for (const Eigen::Vector3f& p : contacts) {
    lo = std::min(lo, s.dir.dot(p));
    hi = std::max(hi, s.dir.dot(p));
  }
  if (hi - lo < std::max(options.min_section_length_m, 1e-6f)) return s;
  s.start = lo;
  s.length = hi - lo;
  s.count = options.num_lines;
  s.restricted = true;
  return s;
}

// A surfel's plane within one section: n . x + offset = 0, n towards the
// camera.
struct LocalPlane {
  Eigen::Vector3f normal;
  float offset_m;
  float SignedDistance(const Eigen::Vector3f& p) const {
    return normal.dot(p) + offset_m;
  }
};

// The points of a surfel in each section, and its plane there: fitted to
// those points when there are enough (the tangent plane of a curved surfel
// near the line), else the surfel's own plane.
struct SectionPoints {
  std::vector<std::vector<int>> members;
  std::vector<LocalPlane> planes;
};

SectionPoints SplitIntoSections(const SurfelGeometry& s, const Sections& sec,
                                const ConvexityOptions& options) {
  SectionPoints out;
  out.members.resize(sec.count);
  for (std::size_t i = 0; i < s.points_m.size(); ++i) {
    const int k = sec.Of(s.points_m[i]);
    if (k >= 0) out.members[k].push_back(static_cast<int>(i));
  }
  const LocalPlane global{s.normal, s.offset_m};
  out.planes.assign(sec.count, global);
  // A section narrower than min_section_plane_width_m is a thin slab of the
  // surfel: its points lie near one line, the plane through them is
  // undetermined (it can turn about that line) and d_p against it means
  // nothing, so such sections keep the global plane.
  if (!options.section_planes || !sec.restricted ||
      sec.length / static_cast<float>(sec.count) <
          options.min_section_plane_width_m) {
    return out;
  }
  std::vector<Eigen::Vector3f> pts;
  for (int k = 0; k < sec.count; ++k) {
    if (out.members[k].size() < 10) continue;
    pts.clear();
    // An even stride keeps the fit cheap on large sections.
    const std::size_t stride =
        std::max<std::size_t>(1, out.members[k].size() / 128);
    for (std::size_t m = 0; m < out.members[k].size(); m += stride) {
      pts.push_back(s.points_m[out.members[k][m]]);
    }
    PlaneFit fit;
    // Nearly collinear slices (a thin sliver) keep the global plane.
    if (FitPlane(pts, &fit).ok() && fit.quality > 0.5f) {
      out.planes[k] = {fit.normal, fit.offset_m};
    }
  }
  return out;
}

// The point of `from` in section k farthest above/below `plane`, skipping
// the outlier fraction of the most distant ones.
std::optional<Eigen::Vector3f> Farthest(
    const SurfelGeometry& from, const std::vector<int>& members,
    const LocalPlane& plane, float outlier_fraction,
    std::vector<std::pair<float, int>>* buf) {
  if (members.empty()) return std::nullopt;
  buf->clear();
  for (int i : members) {
    buf->emplace_back(std::abs(plane.SignedDistance(from.points_m[i])), i);
  }
  const std::size_t rank =
      static_cast<std::size_t>(outlier_fraction * (buf->size() - 1));
  const auto farther = [](const auto& x, const auto& y) {
    return x.first > y.first || (x.first == y.first && x.second < y.second);
  };
  if (rank == 0) {
    return from
        .points_m[std::min_element(buf->begin(), buf->end(), farther)->second];
  }
  // Ties broken by index so the choice does not depend on the library.
  std::nth_element(buf->begin(), buf->begin() + rank, buf->end(), farther);
  return from.points_m[(*buf)[rank].second];
}

// The point of `points` farthest above/below `plane`, skipping the outlier
// fraction of the most distant ones (points is not empty).
Eigen::Vector3f FarthestOf(const std::vector<Eigen::Vector3f>& points,
                           const LocalPlane& plane, float outlier_fraction) {
  std::vector<std::pair<float, int>> buf;
  buf.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    buf.emplace_back(std::abs(plane.SignedDistance(points[i])),
                     static_cast<int>(i));
  }
  const std::size_t rank =
      static_cast<std::size_t>(outlier_fraction * (buf.size() - 1));
  std::nth_element(buf.begin(), buf.begin() + rank, buf.end(),
                   [](const auto& x, const auto& y) {
                     return x.first > y.first ||
                            (x.first == y.first && x.second < y.second);
                   });
  return points[buf[rank].second];
}

// Tangent-plane reading (options.tangent_planes), one section: the points
// of each surfel within tangent_band_m of the section's contacts (`near`, at
// most 16 of them), their planes (the tangent planes near the line) and the
// paper's line between the farthest points, as in the whole-surfel test.
enum class BandLine { kNone, kSmooth, kCreaseOrConcave };

BandLine TestBand(const SurfelGeometry& k, const std::vector<int>& members_k,
                  const SurfelGeometry& j, const std::vector<int>& members_j,
                  const std::vector<Eigen::Vector3f>& near,
                  const ConvexityOptions& options) {
  const float band2 = options.tangent_band_m * options.tangent_band_m;
  const auto in_band = [&](const SurfelGeometry& g, const std::vector<int>& m) {
    std::vector<Eigen::Vector3f> out;
    for (int i : m) {
      const Eigen::Vector3f& p = g.points_m[i];
      for (const Eigen::Vector3f& c : near) {
        if ((p - c).squaredNorm() <= band2) {
          out.push_back(p);
          break;
        }
      }
    }
    return out;
  };
  const std::vector<Eigen::Vector3f> band_k = in_band(k, members_k);
  const std::vector<Eigen::Vector3f> band_j = in_band(j, members_j);
  PlaneFit fit_k, fit_j;
  if (band_k.size() < 10 || band_j.size() < 10 ||
      !FitPlane(band_k, &fit_k).ok() || !FitPlane(band_j, &fit_j).ok() ||
      fit_k.quality <= 0.5f || fit_j.quality <= 0.5f) {
    return BandLine::kNone;
  }
  if (fit_k.normal.dot(fit_j.normal) <
      std::cos(options.max_tangent_angle_rad)) {
    return BandLine::kCreaseOrConcave;
  }
  const LocalPlane plane_k{fit_k.normal, fit_k.offset_m};
  const LocalPlane plane_j{fit_j.normal, fit_j.offset_m};
  const Eigen::Vector3f mid =
      0.5f * (FarthestOf(band_k, plane_j, options.outlier_fraction) +
              FarthestOf(band_j, plane_k, options.outlier_fraction));
  const bool concave =
      plane_j.SignedDistance(mid) > options.tangent_tolerance_m ||
      plane_k.SignedDistance(mid) > options.tangent_tolerance_m;
  return concave ? BandLine::kCreaseOrConcave : BandLine::kSmooth;
}

// True when more than half of the sections give a band line and none of
// them is a crease or concave: the two surfels continue one smooth surface.
// (Sections at the ends of a curved boundary often hold too few band points
// of one surfel, so not all of them are required.)
bool SmoothContinuation(const SurfelGeometry& k, const SurfelGeometry& j,
                        std::span<const Eigen::Vector3f> contacts,
                        const Sections& s, const SectionPoints& in_k,
                        const SectionPoints& in_j,
                        const ConvexityOptions& options) {
  if (!s.restricted) return false;
  std::vector<std::vector<Eigen::Vector3f>> near(s.count);
  for (const Eigen::Vector3f& c : contacts) {
    const int sec = s.Of(c);
    if (sec >= 0) near[sec].push_back(c);
  }
  // At most 16 contacts per section (an even stride) bound the cost; the
  // band is far wider than their spacing.
  constexpr std::size_t kMaxContacts = 16;
  int lines = 0;
  for (int sec = 0; sec < s.count; ++sec) {
    std::vector<Eigen::Vector3f> sub;
    const std::size_t stride =
        std::max<std::size_t>(1, near[sec].size() / kMaxContacts);
    for (std::size_t c = 0; c < near[sec].size(); c += stride) {
      sub.push_back(near[sec][c]);
    }
    if (sub.empty()) continue;
    switch (
        TestBand(k, in_k.members[sec], j, in_j.members[sec], sub, options)) {
      case BandLine::kNone:
        break;
      case BandLine::kSmooth:
        ++lines;
        break;
      case BandLine::kCreaseOrConcave:
        return false;
    }
  }
  return 2 * lines > s.count;
}

}  // namespace

ConvexityResult TestConvexity(const SurfelGeometry& k, const SurfelGeometry& j,
                              std::span<const Eigen::Vector3f> contact_points_m,
                              const ConvexityOptions& options) {
  ConvexityResult result;
  if (!k.has_plane || !j.has_plane) return result;
  const Sections s = MakeSections(k, j, contact_points_m, options);
  const SectionPoints in_k = SplitIntoSections(k, s, options);
  const SectionPoints in_j = SplitIntoSections(j, s, options);
  const float tau = options.tolerance_m;
  bool any_concave = false, any_convex = false;
  result.max_dp_m = -std::numeric_limits<float>::max();
  std::vector<std::pair<float, int>> buf;
  for (int sec = 0; sec < s.count; ++sec) {
    const LocalPlane& plane_k = in_k.planes[sec];
    const LocalPlane& plane_j = in_j.planes[sec];
    const auto p_k =
        Farthest(k, in_k.members[sec], plane_j, options.outlier_fraction, &buf);
    const auto p_j =
        Farthest(j, in_j.members[sec], plane_k, options.outlier_fraction, &buf);
    if (!p_k || !p_j) continue;
    const Eigen::Vector3f mid = 0.5f * (*p_k + *p_j);
    const float dp_j = plane_j.SignedDistance(mid);
    const float dp_k = plane_k.SignedDistance(mid);
    ++result.lines_tested;
    result.max_dp_m = std::max({result.max_dp_m, dp_j, dp_k});
    if (dp_j > tau || dp_k > tau) {
      any_concave = true;
    } else if (dp_j < -tau || dp_k < -tau) {
      any_convex = true;
    }
  }
  if (result.lines_tested == 0 ||
      (options.require_all_lines && result.lines_tested < options.num_lines)) {
    result.max_dp_m = 0.0f;
    return result;
  }
  result.relation = any_concave  ? ShapeRelation::kConcave
                    : any_convex ? ShapeRelation::kConvex
                                 : ShapeRelation::kFlat;
  if (any_concave && options.tangent_planes &&
      SmoothContinuation(k, j, contact_points_m, s, in_k, in_j, options)) {
    result.relation = ShapeRelation::kFlat;
    result.smooth_continuation = true;
  }
  return result;
}

}  // namespace sg
