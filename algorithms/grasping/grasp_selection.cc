#include "algorithms/grasping/grasp_selection.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "algorithms/grasping/object_outline.h"
#include "algorithms/grasping/shape_descriptor.h"
#include "algorithms/grasping/support_protrusions.h"

namespace sg {
namespace {

// A hypothesis and its rank key, |p_m - surfel mean|.
struct Ranked {
  Grasp grasp;
  float distance_m = 0.0f;
};

// Whether some pixel has a valid point (CountValid() > 0, stopping at the
// first one instead of counting the frame).
bool AnyValidPoint(const Frame& frame) {
  return std::any_of(frame.points.begin(), frame.points.end(),
                     Frame::IsValidPoint);
}

Status CheckInputs(const Frame& frame, const SegmentationResult& seg) {
  if (!frame.IsConsistent()) {
    return InvalidArgumentError(
        "grasp selection: frame '" + frame.id +
        "' is inconsistent (sizes differ from width x height)");
  }
  if (frame.size() == 0 || !AnyValidPoint(frame)) {
    return FailedPreconditionError("grasp selection: frame '" + frame.id +
                                   "' has no valid pixel");
  }
  if (!frame.intrinsics.IsValid()) {
    return InvalidArgumentError("grasp selection: frame '" + frame.id +
                                "' has invalid intrinsics");
  }
  if (seg.surfel_labels.width() != frame.width ||
      seg.surfel_labels.height() != frame.height) {
    return InvalidArgumentError(
        "grasp selection: surfel label image " +
        std::to_string(seg.surfel_labels.width()) + "x" +
        std::to_string(seg.surfel_labels.height()) + " does not match frame '" +
        frame.id + "' " + std::to_string(frame.width) + "x" +
        std::to_string(frame.height));
  }
  return Status::Ok();
}

// The object's grasp: the first ranked hypothesis with free descriptors.
Status BestOfObject(const Frame& frame, const LabelImage& labels,
                    std::vector<Ranked>* ranked, const GraspOptions& options,
                    GraspSelectionStats* stats, const Grasp** best) {
  std::stable_sort(ranked->begin(), ranked->end(),
                   [](const Ranked& a, const Ranked& b) {
                     return a.distance_m < b.distance_m;
                   });
  *best = nullptr;
  int evaluated = 0;
  for (const Ranked& r : *ranked) {
    if (options.max_evaluated_per_object > 0 &&
        evaluated >= options.max_evaluated_per_object) {
      break;
    }
    ++evaluated;
    ++stats->evaluated;
    bool free = false;
    SG_RETURN_IF_ERROR(
        GraspIsCollisionFree(frame, labels, r.grasp, options, &free));
    if (free) {
      *best = &r.grasp;
      return Status::Ok();
    }
    ++stats->rejected;
  }
  return Status::Ok();
}

std::string Describe(const GraspSelectionStats& s) {
  std::string m = std::to_string(s.objects_with_grasp) + " of " +
                  std::to_string(s.objects) + " objects grasped; " +
                  std::to_string(s.hypotheses) + " symmetric pairs on " +
                  std::to_string(s.surfels) + " surfels, " +
                  std::to_string(s.evaluated) + " evaluated, " +
                  std::to_string(s.rejected) +
                  " rejected by the shape descriptor";
  if (s.objects == 0)
    return "no graspable object (no non-support object hypothesis); " + m;
  if (s.objects_with_grasp == 0) return "no graspable object; " + m;
  return m;
}

// Orders the per-object grasps by `rule` (TopGraspRule); ties by score, then
// object label, so the order is deterministic.
void OrderGrasps(const Frame& frame, const SegmentationResult& seg,
                 TopGraspRule rule, std::vector<Grasp>* grasps) {
  const Eigen::Vector2f centre(0.5f * static_cast<float>(frame.width),
                               0.5f * static_cast<float>(frame.height));
  std::vector<std::pair<double, std::size_t>> keyed;  // smaller first
  for (std::size_t i = 0; i < grasps->size(); ++i) {
    const Grasp& g = (*grasps)[i];
    double k = -g.score;
    if (rule == TopGraspRule::kLargestObject) {
      for (const ObjectHypothesis& o : seg.objects) {
        if (o.label == g.object) k = -static_cast<double>(o.pixel_count);
      }
    } else if (rule == TopGraspRule::kNearestImageCentre) {
      k = (0.5f * (g.pixel_g + g.pixel_q) - centre).norm();
    }
    keyed.push_back({k, i});
  }
  std::stable_sort(keyed.begin(), keyed.end(),
                   [grasps](const auto& a, const auto& b) {
                     const Grasp& ga = (*grasps)[a.second];
                     const Grasp& gb = (*grasps)[b.second];
                     if (a.first != b.first) return a.first < b.first;
                     if (ga.score != gb.score) return ga.score > gb.score;
                     return ga.object < gb.object;
                   });
  std::vector<Grasp> ordered;
  for (const auto& k : keyed) ordered.push_back((*grasps)[k.second]);
  *grasps = std::move(ordered);
}

// The objects whose surfels are grasped: the non-support hypotheses and,
// with grasp_support_minor_surfels, every surfel of a support hypothesis
// except its largest (the plane itself) as a one-surfel object.
std::vector<ObjectHypothesis> GraspableObjects(const SegmentationResult& seg,
                                               const GraspOptions& options) {
  std::unordered_map<Label, std::size_t> size_by_id;
  for (const Surfel& s : seg.surfels) size_by_id[s.id] = s.pixels.size();
  std::vector<ObjectHypothesis> out;
  for (const ObjectHypothesis& o : seg.objects) {
    if (!o.is_support) {
      out.push_back(o);
      continue;
    }
    if (!options.grasp_support_minor_surfels || o.surfels.empty()) continue;
    Label largest = o.surfels.front();
    for (Label id : o.surfels) {
      if (size_by_id[id] > size_by_id[largest]) largest = id;
    }
    for (Label id : o.surfels) {
      if (id == largest) continue;
      ObjectHypothesis single = o;
      single.is_support = false;
      single.surfels = {id};
      single.pixel_count = size_by_id[id];
      out.push_back(single);
    }
  }
  return out;
}

}  // namespace

std::array<Eigen::Vector2f, 4> GraspRectangleFor(
    const Eigen::Vector2f& pixel_g, const Eigen::Vector2f& pixel_q, float z_m,
    const CameraIntrinsics& intrinsics, const GraspOptions& options) {
  const float m_to_px = 0.5f * (intrinsics.fx_px + intrinsics.fy_px) / z_m;
  const Eigen::Vector2f d = pixel_q - pixel_g;
  const Eigen::Vector2f e = d.norm() > 0.0f ? Eigen::Vector2f(d.normalized())
                                            : Eigen::Vector2f::UnitX();
  const Eigen::Vector2f perp(-e.y(), e.x());
  const Eigen::Vector2f c = 0.5f * (pixel_g + pixel_q);
  const float half_len = 0.5f * d.norm() + options.rect_margin_m * m_to_px;
  const float half_h = 0.5f * options.finger_width_m * m_to_px;
  return {c - half_len * e - half_h * perp, c + half_len * e - half_h * perp,
          c + half_len * e + half_h * perp, c - half_len * e + half_h * perp};
}

float GraspRankDistanceM(const Eigen::Vector3f& p_g, const Eigen::Vector3f& q_g,
                         const Surfel& surfel, const GraspOptions& options) {
  const float to_mid = (0.5f * (p_g + q_g) - surfel.centroid_m).norm();
  if (options.rank_distance == GraspRankDistance::kMidpoint) return to_mid;
  const float half_width = 0.5f * (q_g - p_g).norm();
  return std::sqrt(to_mid * to_mid + half_width * half_width);
}

Grasp MakeGrasp(const SurfelBoundary& boundary, const SymmetricPair& pair,
                const Surfel& surfel, Label object,
                const CameraIntrinsics& intrinsics,
                const GraspOptions& options) {
  const BoundaryPoint& a = boundary.points[pair.a];
  const BoundaryPoint& b = boundary.points[pair.b];
  Grasp g;
  g.p_g = a.point_m;
  g.q_g = b.point_m;
  g.L_r = GraspReferenceFrame(g.p_g, g.q_g, boundary.surface_normal);
  const Eigen::Vector3f p_m = 0.5f * (g.p_g + g.q_g);
  const Eigen::Vector3f n_pm = g.L_r.col(2);
  g.approach_point_m = p_m + options.approach_distance_m * n_pm;
  g.approach_dir = -n_pm;
  g.T_camera_gripper = Eigen::Isometry3f::Identity();
  g.T_camera_gripper.linear() = g.L_r;
  g.T_camera_gripper.translation() = p_m;
  g.width_m = pair.width_m;
  g.pregrasp_opening_m = options.max_opening_m;
  const float distance = GraspRankDistanceM(g.p_g, g.q_g, surfel, options);
  g.score = 1.0f / (1.0f + distance / options.score_scale_m);
  g.object = object;
  g.surfel = surfel.id;
  g.pixel_g = a.uv_px;
  g.pixel_q = b.uv_px;
  g.rect_px =
      GraspRectangleFor(g.pixel_g, g.pixel_q, p_m.z(), intrinsics, options);
  return g;
}

Status GraspIsCollisionFree(const Frame& frame, const LabelImage& surfel_labels,
                            const Grasp& grasp, const GraspOptions& options,
                            bool* free) {
  ShapeDescriptor dg, dq;
  SG_RETURN_IF_ERROR(ComputeShapeDescriptor(
      frame, surfel_labels, grasp.surfel, grasp.pixel_g, grasp.p_g,
      grasp.pixel_q, options, &dg, grasp.L_r.col(2)));
  *free = false;
  if (!dg.free) return Status::Ok();
  SG_RETURN_IF_ERROR(ComputeShapeDescriptor(
      frame, surfel_labels, grasp.surfel, grasp.pixel_q, grasp.q_g,
      grasp.pixel_g, options, &dq, grasp.L_r.col(2)));
  *free = dq.free;
  return Status::Ok();
}

Status GenerateSurfelGrasps(const Frame& frame, const LabelImage& surfel_labels,
                            const Surfel& surfel, Label object,
                            const GraspOptions& options,
                            std::vector<Grasp>* grasps,
                            GraspSelectionStats* stats) {
  SurfelBoundary boundary;
  SG_RETURN_IF_ERROR(
      ExtractSurfelBoundary(frame, surfel_labels, surfel, options, &boundary));
  if (boundary.points.empty()) return Status::Ok();
  std::vector<SymmetricPair> pairs;
  SG_RETURN_IF_ERROR(
      FindSymmetricPairs(boundary, frame.intrinsics, options, &pairs));
  if (stats != nullptr) {
    ++stats->surfels;
    stats->boundary_points += static_cast<int>(boundary.points.size());
    stats->hypotheses += static_cast<int>(pairs.size());
  }
  for (const SymmetricPair& pair : pairs) {
    grasps->push_back(
        MakeGrasp(boundary, pair, surfel, object, frame.intrinsics, options));
  }
  return Status::Ok();
}

Status SelectGrasps(const Frame& frame, const SegmentationResult& input,
                    const GraspOptions& options, std::vector<Grasp>* grasps,
                    GraspSelectionStats* stats, const PointFeatures* features) {
  std::string why;
  if (!options.IsValid(&why)) return InvalidArgumentError(why);
  SG_RETURN_IF_ERROR(CheckInputs(frame, input));
  // With support_protrusion_m, a copy with the protrusions split off.
  SegmentationResult split;
  if (options.support_protrusion_m > 0.0f) {
    SG_RETURN_IF_ERROR(SplitSupportProtrusions(frame, input, options, &split,
                                               nullptr, features));
  }
  if (options.grasp_object_outline && options.support_protrusion_m <= 0.0f)
    split = input;
  const bool copied =
      options.support_protrusion_m > 0.0f || options.grasp_object_outline;
  std::vector<ObjectHypothesis> objects =
      GraspableObjects(copied ? split : input, options);
  // With grasp_object_outline, each object's surfels become one (the copy).
  if (options.grasp_object_outline)
    SG_RETURN_IF_ERROR(MergeObjectSurfels(frame, &objects, &split));
  const SegmentationResult& seg = copied ? split : input;
  grasps->clear();
  *stats = GraspSelectionStats();
  std::unordered_map<Label, const Surfel*> surfel_by_id;
  for (const Surfel& s : seg.surfels) surfel_by_id[s.id] = &s;
  for (const ObjectHypothesis& object : objects) {
    ++stats->objects;
    std::vector<Ranked> ranked;
    for (Label id : object.surfels) {
      const auto it = surfel_by_id.find(id);
      if (it == surfel_by_id.end()) {
        return InvalidArgumentError("grasp selection: object " +
                                    std::to_string(object.label) +
                                    " lists surfel " + std::to_string(id) +
                                    ", which is not in the segmentation");
      }
      std::vector<Grasp> generated;
      SG_RETURN_IF_ERROR(GenerateSurfelGrasps(frame, seg.surfel_labels,
                                              *it->second, object.label,
                                              options, &generated, stats));
      for (Grasp& g : generated) {
        const float d = GraspRankDistanceM(g.p_g, g.q_g, *it->second, options);
        ranked.push_back({std::move(g), d});
      }
    }
    const Grasp* best = nullptr;
    SG_RETURN_IF_ERROR(
        BestOfObject(frame, seg.surfel_labels, &ranked, options, stats, &best));
    if (best != nullptr) {
      grasps->push_back(*best);
      ++stats->objects_with_grasp;
    }
  }
  OrderGrasps(frame, seg, options.top_grasp_rule, grasps);
  stats->message = Describe(*stats);
  return Status::Ok();
}

}  // namespace sg
