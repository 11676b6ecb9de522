#include "algorithms/grouping/surfel_stats.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "algorithms/grouping/plane_fit.h"
#include "algorithms/surfels/surfel_builder.h"

namespace sg {
namespace {

Status CheckSizes(const Frame& frame, const LabelImage& labels) {
  if (!frame.IsConsistent()) {
    return InvalidArgumentError("frame '" + frame.id +
                                "' is inconsistent (sizes disagree)");
  }
  if (labels.width() != frame.width || labels.height() != frame.height) {
    return InvalidArgumentError(
        "surfel label image is " + std::to_string(labels.width()) + "x" +
        std::to_string(labels.height()) + " but frame '" + frame.id + "' is " +
        std::to_string(frame.width) + "x" + std::to_string(frame.height));
  }
  return Status::Ok();
}

// sRGB (D65) to CIE Lab, the standard formulas.
Eigen::Vector3f RgbToLab(const Rgb8& c) {
  auto linear = [](std::uint8_t v) {
    const float s = v / 255.0f;
    return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
  };
  const float r = linear(c.r), g = linear(c.g), b = linear(c.b);
  const float x = (0.4124f * r + 0.3576f * g + 0.1805f * b) / 0.95047f;
  const float y = 0.2126f * r + 0.7152f * g + 0.0722f * b;
  const float z = (0.0193f * r + 0.1192f * g + 0.9505f * b) / 1.08883f;
  auto f = [](float t) {
    return t > 0.008856f ? std::cbrt(t) : 7.787f * t + 16.0f / 116.0f;
  };
  const float fx = f(x), fy = f(y), fz = f(z);
  return {116.0f * fy - 16.0f, 500.0f * (fx - fy), 200.0f * (fy - fz)};
}

// A plane through the centroid facing the camera, for surfels too small or
// degenerate to fit one.
Eigen::Vector3f FacingCamera(const Eigen::Vector3f& centroid) {
  const float n = centroid.norm();
  return n > 0.0f ? Eigen::Vector3f(-centroid / n) : Eigen::Vector3f(0, 0, -1);
}

void FinishSurfel(const Frame& frame,
                  const std::vector<Eigen::Vector3f>* normals, Surfel* s) {
  std::vector<Eigen::Vector3f> pts;
  pts.reserve(s->pixels.size());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d lab = Eigen::Vector3d::Zero();
  Eigen::Vector3f normal_sum = Eigen::Vector3f::Zero();
  for (std::uint32_t i : s->pixels) {
    pts.push_back(frame.points[i]);
    sum += frame.points[i].cast<double>();
    lab += RgbToLab(frame.colors[i]).cast<double>();
    if (normals != nullptr && std::isfinite((*normals)[i].z())) {
      const Eigen::Vector3f& n = (*normals)[i];
      normal_sum += n.dot(frame.points[i]) > 0.0f ? Eigen::Vector3f(-n) : n;
    }
  }
  const double count = std::max<std::size_t>(1, s->pixels.size());
  s->centroid_m = (sum / count).cast<float>();
  s->mean_lab = (lab / count).cast<float>();
  PlaneFit fit;
  Eigen::Vector3f plane_normal = FacingCamera(s->centroid_m);
  if (FitPlane(pts, &fit).ok()) plane_normal = fit.normal;
  s->plane = Eigen::Hyperplane<float, 3>(plane_normal, s->centroid_m);
  s->mean_normal =
      normal_sum.norm() > 0.0f ? normal_sum.normalized() : plane_normal;
  s->mean_beta_rad = 0.0f;
}

// Centroid, plane and mean normal of gathered points.
void FinishGeometry(const Surfel& surfel, SurfelGeometry* g) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (const Eigen::Vector3f& p : g->points_m) sum += p;
  if (!g->points_m.empty()) g->centroid_m = sum / g->points_m.size();
  g->normal = FacingCamera(g->centroid_m);
  PlaneFit fit;
  g->has_plane = FitPlane(g->points_m, &fit).ok();
  if (g->has_plane) {
    g->normal = fit.normal;
    g->plane_rms_m = fit.rms_m;
  }
  g->offset_m = -g->normal.dot(g->centroid_m);
  Eigen::Vector3f mn = surfel.mean_normal;
  if (!std::isfinite(mn.squaredNorm()) || mn.squaredNorm() < 1e-6f) {
    mn = g->normal;
  }
  mn.normalize();
  g->mean_normal = mn.dot(g->centroid_m) > 0.0f ? Eigen::Vector3f(-mn) : mn;
}

}  // namespace

Status ComputeSurfelStats(const Frame& frame, const LabelImage& labels,
                          const std::vector<Eigen::Vector3f>* normals,
                          std::vector<Surfel>* surfels) {
  SG_RETURN_IF_ERROR(CheckSizes(frame, labels));
  if (normals != nullptr && normals->size() != frame.size()) {
    return InvalidArgumentError("normals of frame '" + frame.id + "' have " +
                                std::to_string(normals->size()) +
                                " entries, expected " +
                                std::to_string(frame.size()));
  }
  std::vector<int> index(static_cast<std::size_t>(labels.MaxLabel()) + 1, -1);
  surfels->clear();
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] != kUnlabeled) index[labels[i]] = 0;
  }
  for (std::size_t l = 1; l < index.size(); ++l) {
    if (index[l] < 0) continue;
    index[l] = static_cast<int>(surfels->size());
    surfels->emplace_back().id = static_cast<Label>(l);
  }
  for (int v = 0; v < labels.height(); ++v) {
    for (int u = 0; u < labels.width(); ++u) {
      const Label l = labels.at(u, v);
      if (l == kUnlabeled) continue;
      const std::size_t i = labels.Index(u, v);
      Surfel& s = (*surfels)[index[l]];
      if (frame.IsValid(i)) s.pixels.push_back(static_cast<std::uint32_t>(i));
      if (IsSurfelBoundaryPixel(labels, u, v)) {
        s.boundary.push_back(static_cast<std::uint32_t>(i));
      }
    }
  }
  for (Surfel& s : *surfels) FinishSurfel(frame, normals, &s);
  return Status::Ok();
}

Status GatherSurfelGeometry(const Frame& frame, const LabelImage& labels,
                            const std::vector<Surfel>& surfels,
                            std::size_t max_points,
                            std::vector<SurfelGeometry>* geometry) {
  SG_RETURN_IF_ERROR(CheckSizes(frame, labels));
  const std::size_t max_label = labels.MaxLabel();
  std::vector<int> index(max_label + 1, -1);
  for (std::size_t k = 0; k < surfels.size(); ++k) {
    const Label id = surfels[k].id;
    if (id == kUnlabeled || id > max_label || index[id] >= 0) {
      return InvalidArgumentError(
          "surfel list of frame '" + frame.id + "' has id " +
          std::to_string(id) +
          (id == kUnlabeled
               ? " (0 is reserved)"
               : (id > max_label ? " absent from the label image" : " twice")));
    }
    index[id] = static_cast<int>(k);
  }
  geometry->assign(surfels.size(), SurfelGeometry());
  // One pass over runs of equal labels: the pixel counts and each surfel's
  // valid pixels in raster order.
  std::vector<std::vector<std::uint32_t>> valid(surfels.size());
  for (std::size_t k = 0; k < surfels.size(); ++k)
    valid[k].reserve(surfels[k].pixels.size());
  const Label* lab = labels.data().data();
  const std::size_t n = labels.size();
  for (std::size_t i = 0; i < n;) {
    const Label l = lab[i];
    std::size_t end = i + 1;
    while (end < n && lab[end] == l) ++end;
    if (l == kUnlabeled) {
      i = end;
      continue;
    }
    if (index[l] < 0) {
      return InvalidArgumentError("label " + std::to_string(l) +
                                  " of the surfel image of frame '" + frame.id +
                                  "' has no Surfel entry");
    }
    const int k = index[l];
    (*geometry)[k].pixel_count += end - i;
    std::vector<std::uint32_t>& list = valid[k];
    for (; i < end; ++i) {
      if (frame.IsValid(i)) list.push_back(static_cast<std::uint32_t>(i));
    }
  }
  // An even stride in raster order keeps every row of a large surfel
  // represented, so extreme points and histograms survive the cap.
  for (std::size_t k = 0; k < surfels.size(); ++k) {
    SurfelGeometry& g = (*geometry)[k];
    g.id = surfels[k].id;
    g.valid_point_count = valid[k].size();
    std::size_t stride = 1;
    if (max_points > 0 && g.valid_point_count > max_points) {
      stride = (g.valid_point_count + max_points - 1) / max_points;
    }
    g.points_m.reserve(g.valid_point_count / stride + 1);
    for (std::size_t j = 0; j < valid[k].size(); j += stride) {
      g.points_m.push_back(frame.points[valid[k][j]]);
    }
  }
  for (std::size_t k = 0; k < surfels.size(); ++k) {
    FinishGeometry(surfels[k], &(*geometry)[k]);
  }
  return Status::Ok();
}

}  // namespace sg
