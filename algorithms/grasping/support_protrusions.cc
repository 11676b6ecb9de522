#include "algorithms/grasping/support_protrusions.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "algorithms/grasping/pixel_lab.h"

namespace sg {
namespace {

// The plane n . x + d = 0 of a surfel, n towards the camera.
bool CameraFacingPlane(const Surfel& s, Eigen::Vector3f* n, float* d) {
  *n = s.plane.normal();
  if (!n->allFinite() || n->norm() < 1e-6f) return false;
  *n = n->normalized();
  *d = s.plane.offset() / s.plane.normal().norm();
  if (n->dot(s.centroid_m) > 0.0f) {  // camera (origin) on the negative side
    *n = -*n;
    *d = -*d;
  }
  return true;
}

// Adds one region (pixel indices) as a new surfel and one-surfel object.
void AddRegion(const Frame& frame, const std::vector<std::uint32_t>& pixels,
               const Eigen::Vector3f& n, const ObjectHypothesis& support,
               SegmentationResult* out) {
  Surfel s;
  s.id = static_cast<Label>(out->surfel_labels.MaxLabel() + 1);
  s.pixels = pixels;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  ObjectHypothesis h = support;
  h.is_support = false;
  h.surfels = {s.id};
  h.pixel_count = pixels.size();
  h.min_u_px = h.min_v_px = 1 << 30;
  h.max_u_px = h.max_v_px = -1;
  for (std::uint32_t i : pixels) {
    out->surfel_labels.data()[i] = s.id;
    sum += frame.points[i].cast<double>();
    const int u = static_cast<int>(i % frame.width);
    const int v = static_cast<int>(i / frame.width);
    h.min_u_px = std::min(h.min_u_px, u);
    h.max_u_px = std::max(h.max_u_px, u);
    h.min_v_px = std::min(h.min_v_px, v);
    h.max_v_px = std::max(h.max_v_px, v);
  }
  s.centroid_m = (sum / static_cast<double>(pixels.size())).cast<float>();
  s.mean_normal = n;
  s.plane = Eigen::Hyperplane<float, 3>(n, s.centroid_m);
  out->surfels.push_back(std::move(s));
  out->objects.push_back(std::move(h));
}

// Height above the plane beyond which a pixel at depth z_m protrudes:
// k sigma(z) with protrusion_noise_sigmas, else support_protrusion_m.
float ProtrusionThresholdM(const GraspOptions& o, float z_m) {
  if (o.protrusion_noise_sigmas <= 0.0f) return o.support_protrusion_m;
  return o.protrusion_noise_sigmas * o.protrusion_noise_coeff_per_m * z_m * z_m;
}

// The pixels the split looks at: the plane surfel's own and, with
// protrusion_include_unlabelled, the valid unlabelled pixels inside its outer
// contour (holes of the surfel where the surfel stage labelled nothing).
std::vector<std::uint32_t> CandidatePixels(const Frame& frame,
                                           const LabelImage& labels,
                                           const Surfel& plane,
                                           const GraspOptions& options) {
  std::vector<std::uint32_t> out = plane.pixels;
  if (!options.protrusion_include_unlabelled || plane.pixels.empty())
    return out;
  // Within the surfel's bounding box only (most split surfels are small).
  const int w = frame.width;
  int u0 = w, v0 = frame.height, u1 = -1, v1 = -1;
  for (std::uint32_t i : plane.pixels) {
    const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  }
  cv::Mat own(v1 - v0 + 1, u1 - u0 + 1, CV_8U, cv::Scalar(0));
  for (std::uint32_t i : plane.pixels) {
    own.at<std::uint8_t>(static_cast<int>(i / w) - v0,
                         static_cast<int>(i % w) - u0) = 255;
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(own, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::Mat enclosed(own.size(), CV_8U, cv::Scalar(0));
  cv::drawContours(enclosed, contours, -1, cv::Scalar(255), cv::FILLED);
  for (int v = v0; v <= v1; ++v) {
    const std::uint8_t* row = enclosed.ptr<std::uint8_t>(v - v0);
    for (int u = u0; u <= u1; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      if (row[u - u0] != 0 && labels.data()[i] == 0 && frame.IsValid(i))
        out.push_back(static_cast<std::uint32_t>(i));
    }
  }
  return out;
}

// Per-pixel "differs from the plane surfel in colour" (Eq. 2's D_c against
// the per-channel median of the candidates), 1 per candidate in order.
std::vector<std::uint8_t> ColourOutliers(
    const PixelLab8& lab8, const std::vector<std::uint32_t>& candidates,
    float max_lab) {
  std::vector<std::array<std::uint8_t, 3>> lab(candidates.size());
  int hist[3][256] = {};
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    lab[k] = lab8.At(candidates[k]);
    for (int c = 0; c < 3; ++c) ++hist[c][lab[k][c]];
  }
  float median[3] = {0, 0, 0};
  for (int c = 0; c < 3; ++c) {
    std::size_t acc = 0;
    for (int b = 0; b < 256; ++b) {
      acc += hist[c][b];
      if (2 * acc >= candidates.size()) {
        median[c] = static_cast<float>(b);
        break;
      }
    }
  }
  // 8-bit L is scaled by 255 / 100; a and b are in Lab units already.
  constexpr float kL = 100.0f / 255.0f;
  std::vector<std::uint8_t> out(candidates.size(), 0);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const float dl = kL * (lab[k][0] - median[0]);
    const float da = lab[k][1] - median[1], db = lab[k][2] - median[2];
    out[k] = dl * dl + da * da + db * db > max_lab * max_lab ? 1 : 0;
  }
  return out;
}

// Splits the regions of `plane` (a surfel of `owner`) standing above its
// plane (ProtrusionThresholdM) off as surfels of their own; `lab8` (null:
// no colour test) for protrusion_colour_lab.
void SplitPlane(const Frame& frame, const PixelLab8* lab8, const Surfel& plane,
                const ObjectHypothesis& owner, const GraspOptions& options,
                SegmentationResult* out, int* count) {
  Eigen::Vector3f n;
  float d = 0.0f;
  if (!CameraFacingPlane(plane, &n, &d)) return;
  // The current labels: unlabelled pixels an earlier split took are no
  // longer 0.
  const std::vector<std::uint32_t> candidates =
      CandidatePixels(frame, out->surfel_labels, plane, options);
  const bool colour = lab8 != nullptr;
  const std::vector<std::uint8_t> off_colour =
      colour ? ColourOutliers(*lab8, candidates, options.protrusion_colour_lab)
             : std::vector<std::uint8_t>();
  cv::Mat mask(frame.height, frame.width, CV_8U, cv::Scalar(0));
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const std::uint32_t i = candidates[k];
    if (!frame.IsValid(i)) continue;
    const float h = n.dot(frame.points[i]) + d;
    if (h > ProtrusionThresholdM(options, frame.points[i].z()) ||
        (colour && off_colour[k] != 0 &&
         h > options.protrusion_colour_min_height_m)) {
      mask.data[i] = 255;
    }
  }
  // An opening drops the isolated noisy pixels of the plane.
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  cv::Mat components;
  const int k = cv::connectedComponents(mask, components, 8, CV_32S);
  std::vector<std::vector<std::uint32_t>> regions(k);
  for (std::uint32_t i : candidates) {
    const int c = components.ptr<int>()[i];
    if (c > 0) regions[c].push_back(i);
  }
  for (int c = 1; c < k; ++c) {
    if (static_cast<int>(regions[c].size()) < options.min_protrusion_pixels)
      continue;
    // Raster order (the unlabelled pixels were appended).
    if (options.protrusion_include_unlabelled)
      std::sort(regions[c].begin(), regions[c].end());
    AddRegion(frame, regions[c], n, owner, out);
    if (count != nullptr) ++*count;
  }
}

}  // namespace

float SurfelMinorExtentM(const Frame& frame, const Surfel& surfel) {
  // Every k-th valid pixel, at most ~2000 points: the extent, not the
  // exact moments, is needed.
  const std::size_t step =
      std::max<std::size_t>(1, surfel.pixels.size() / 2000);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  double n = 0.0;
  for (std::size_t k = 0; k < surfel.pixels.size(); k += step) {
    const std::uint32_t i = surfel.pixels[k];
    if (i >= frame.size() || !frame.IsValid(i)) continue;
    const Eigen::Vector3d p = frame.points[i].cast<double>();
    sum += p;
    outer += p * p.transpose();
    n += 1.0;
  }
  if (n < 3.0) return 0.0f;
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Matrix3d cov = outer / n - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  // Ascending eigenvalues: [1] is the minor in-plane axis. A uniform
  // distribution over a width w has variance w^2 / 12.
  return static_cast<float>(
      std::sqrt(12.0 * std::max(0.0, eig.eigenvalues()[1])));
}

Status SplitSupportProtrusions(const Frame& frame,
                               const SegmentationResult& seg,
                               const GraspOptions& options,
                               SegmentationResult* out, int* count,
                               const PointFeatures* features) {
  *out = seg;
  if (count != nullptr) *count = 0;
  if (options.support_protrusion_m <= 0.0f) return Status::Ok();
  if (seg.surfel_labels.width() != frame.width ||
      seg.surfel_labels.height() != frame.height) {
    return InvalidArgumentError(
        "support protrusions: surfel labels of frame '" + frame.id +
        "' do not match its size");
  }
  std::unordered_map<Label, const Surfel*> by_id;
  for (const Surfel& s : seg.surfels) by_id[s.id] = &s;
  // The colour test reads each candidate's Lab (no full-frame conversion).
  const PixelLab8 pixel_lab(frame, features);
  const PixelLab8* lab8 =
      options.protrusion_colour_lab > 0.0f && pixel_lab.available() ? &pixel_lab
                                                                    : nullptr;
  for (const ObjectHypothesis& o : seg.objects) {
    const Surfel* plane = nullptr;  // the support's plane: its largest surfel
    if (o.is_support) {
      for (Label id : o.surfels) {
        const auto it = by_id.find(id);
        if (it == by_id.end()) continue;
        if (plane == nullptr ||
            it->second->pixels.size() > plane->pixels.size())
          plane = it->second;
      }
      if (plane != nullptr)
        SplitPlane(frame, lab8, *plane, o, options, out, count);
    }
    if (options.protrusion_min_extent_m <= 0.0f) continue;
    for (Label id : o.surfels) {
      const auto it = by_id.find(id);
      if (it == by_id.end() || it->second == plane) continue;
      if (SurfelMinorExtentM(frame, *it->second) >
          options.protrusion_min_extent_m) {
        SplitPlane(frame, lab8, *it->second, o, options, out, count);
      }
    }
  }
  return Status::Ok();
}

}  // namespace sg
