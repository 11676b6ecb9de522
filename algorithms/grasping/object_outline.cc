#include "algorithms/grasping/object_outline.h"

#include <algorithm>
#include <limits>
#include <string>
#include <unordered_map>

#include "algorithms/surfels/surfel_builder.h"

namespace sg {
namespace {

// The pixel-weighted union of `members` as surfel `id`, without its
// boundary (UnionBoundary, once the label image holds the union).
Surfel UnionSurfel(const std::vector<const Surfel*>& members, Label id) {
  Surfel u;
  u.id = id;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  Eigen::Vector3d lab = Eigen::Vector3d::Zero();
  double beta = 0.0, total = 0.0;
  for (const Surfel* s : members) {
    const double w = static_cast<double>(s->pixels.size());
    u.pixels.insert(u.pixels.end(), s->pixels.begin(), s->pixels.end());
    centroid += w * s->centroid_m.cast<double>();
    // Each member's normal towards the camera (at the origin) before the sum.
    Eigen::Vector3d n = s->mean_normal.cast<double>();
    if (n.dot(s->centroid_m.cast<double>()) > 0.0) n = -n;
    normal += w * n;
    lab += w * s->mean_lab.cast<double>();
    beta += w * s->mean_beta_rad;
    total += w;
  }
  std::sort(u.pixels.begin(), u.pixels.end());
  if (total <= 0.0) return u;
  u.centroid_m = (centroid / total).cast<float>();
  if (normal.norm() > 1e-9) u.mean_normal = normal.normalized().cast<float>();
  u.plane = Eigen::Hyperplane<float, 3>(u.mean_normal, u.centroid_m);
  u.mean_lab = (lab / total).cast<float>();
  u.mean_beta_rad = static_cast<float>(beta / total);
  return u;
}

// The pixels of `u` on its boundary in `labels` (where u's pixels carry its
// id): IsSurfelBoundaryPixel, the definition BuildSurfels uses. Not the
// members' lists: a member's pixel next to another member is interior to
// the union (and a member's interior pixel may border a pixel of the
// member's label that u.pixels does not hold, e.g. one without a valid
// point in ComputeSurfelStats' surfels).
std::vector<std::uint32_t> UnionBoundary(const LabelImage& labels,
                                         const Surfel& u) {
  std::vector<std::uint32_t> boundary;
  const std::uint32_t w = static_cast<std::uint32_t>(labels.width());
  for (std::uint32_t i : u.pixels) {  // sorted: so is the boundary
    if (IsSurfelBoundaryPixel(labels, static_cast<int>(i % w),
                              static_cast<int>(i / w)))
      boundary.push_back(i);
  }
  return boundary;
}

}  // namespace

Status MergeObjectSurfels(const Frame& frame,
                          std::vector<ObjectHypothesis>* objects,
                          SegmentationResult* seg) {
  std::unordered_map<Label, std::size_t> index_by_id;
  for (std::size_t k = 0; k < seg->surfels.size(); ++k)
    index_by_id[seg->surfels[k].id] = k;
  std::uint32_t next = seg->surfel_labels.MaxLabel();
  for (const Surfel& s : seg->surfels)
    next = std::max<std::uint32_t>(next, s.id);
  for (ObjectHypothesis& o : *objects) {
    if (o.surfels.size() < 2) continue;
    std::vector<const Surfel*> members;
    for (Label id : o.surfels) {
      const auto it = index_by_id.find(id);
      if (it == index_by_id.end()) break;
      members.push_back(&seg->surfels[it->second]);
    }
    if (members.size() != o.surfels.size()) continue;
    if (next + 1 > std::numeric_limits<Label>::max()) {
      return FailedPreconditionError(
          "object outline: more than " +
          std::to_string(std::numeric_limits<Label>::max()) +
          " surfels in frame '" + frame.id + "'");
    }
    const Label id = static_cast<Label>(++next);
    Surfel u = UnionSurfel(members, id);
    for (std::uint32_t i : u.pixels) {
      if (i >= seg->surfel_labels.size()) {
        return InvalidArgumentError("object outline: object " +
                                    std::to_string(o.label) +
                                    " has a pixel index " + std::to_string(i) +
                                    " outside frame '" + frame.id + "'");
      }
      seg->surfel_labels.data()[i] = id;
    }
    u.boundary = UnionBoundary(seg->surfel_labels, u);
    o.surfels = {id};
    index_by_id[id] = seg->surfels.size();
    seg->surfels.push_back(std::move(u));
  }
  return Status::Ok();
}

}  // namespace sg
