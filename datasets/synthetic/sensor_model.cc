#include "datasets/synthetic/sensor_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "datasets/synthetic/mosd_labels.h"
#include "datasets/synthetic/random.h"

namespace sg::synth {

bool SensorModelOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(axial_noise_coeff_per_m >= 0)) {
    return fail("axial_noise_coeff_per_m must be >= 0");
  }
  if (!(axial_noise_correlation_px >= 0 && axial_noise_correlation_px <= 50)) {
    return fail("axial_noise_correlation_px must be in [0, 50]");
  }
  if (!(disparity_step_px > 0)) return fail("disparity_step_px must be > 0");
  if (!(baseline_m > 0)) return fail("baseline_m must be > 0");
  if (!(dropout_probability >= 0 && dropout_probability < 1)) {
    return fail("dropout_probability must be in [0, 1)");
  }
  if (!(max_incidence_rad > 0 && max_incidence_rad <= std::numbers::pi / 2)) {
    return fail("max_incidence_rad must be in (0, pi/2]");
  }
  if (!(min_depth_m >= 0 && max_depth_m > min_depth_m)) {
    return fail("need 0 <= min_depth_m < max_depth_m");
  }
  return true;
}

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Scans each row from right to left: a pixel whose projector column
// u - f b / z lies right of a column already claimed by a pixel further right
// is behind a nearer surface as the projector sees it.
void MarkShadows(const Frame& f, double fb, std::vector<char>* invalid) {
  for (int v = 0; v < f.height; ++v) {
    double min_column = std::numeric_limits<double>::infinity();
    for (int u = f.width - 1; u >= 0; --u) {
      const std::size_t i = static_cast<std::size_t>(v) * f.width + u;
      if ((*invalid)[i] || !f.IsValid(i)) continue;
      const double column = u - fb / f.points[i].z();
      if (column > min_column + 1e-9) {
        (*invalid)[i] = 1;
      } else {
        min_column = column;
      }
    }
  }
}

void Invalidate(std::size_t i, Frame* frame) {
  frame->points[i] = Eigen::Vector3f(kNaN, kNaN, kNaN);
  FrameGroundTruth& gt = frame->ground_truth;
  if (gt.object_labels && gt.object_labels->size() == frame->size()) {
    (*gt.object_labels)[i] = kUnlabeled;
  }
  if (gt.patch_labels && gt.patch_labels->size() == frame->size()) {
    (*gt.patch_labels)[i] = kUnlabeled;
  }
  if (gt.part_labels && gt.part_labels->size() == frame->size()) {
    (*gt.part_labels)[i] = kUnlabeled;
  }
}

// The correlated axial noise field: iid standard normals smoothed by a
// separable Gaussian of `sigma_px` (edges clamped), divided by the filter's
// gain sqrt(sum_k w_k^2) per axis so every pixel keeps unit variance.
std::vector<float> CorrelatedNoise(int width, int height, double sigma_px,
                                   Rng* rng) {
  const std::size_t n = static_cast<std::size_t>(width) * height;
  std::vector<float> field(n), tmp(n);
  for (float& x : field) x = static_cast<float>(rng->Normal());
  const int r = static_cast<int>(std::ceil(3.0 * sigma_px));
  std::vector<double> w(2 * r + 1);
  double sum = 0.0, sum2 = 0.0;
  for (int k = -r; k <= r; ++k) {
    w[k + r] = std::exp(-0.5 * k * k / (sigma_px * sigma_px));
    sum += w[k + r];
  }
  for (double& x : w) x /= sum, sum2 += x * x;
  const double gain = 1.0 / std::sqrt(sum2);
  auto pass = [&](const std::vector<float>& in, std::vector<float>* out,
                  bool along_u) {
    for (int v = 0; v < height; ++v) {
      for (int u = 0; u < width; ++u) {
        double acc = 0.0;
        for (int k = -r; k <= r; ++k) {
          const int uu = along_u ? std::clamp(u + k, 0, width - 1) : u;
          const int vv = along_u ? v : std::clamp(v + k, 0, height - 1);
          acc += w[k + r] * in[static_cast<std::size_t>(vv) * width + uu];
        }
        (*out)[static_cast<std::size_t>(v) * width + u] =
            static_cast<float>(acc * gain);
      }
    }
  };
  pass(field, &tmp, true);
  pass(tmp, &field, false);
  return field;
}

// New depth of one valid pixel after noise (`normal`: its standard normal
// draw) and quantisation.
double MeasureDepth(const SensorModelOptions& o, double fb, double z,
                    double normal) {
  if (o.axial_noise) z += normal * o.axial_noise_coeff_per_m * z * z;
  if (o.disparity_quantization && z > 0) {
    const double steps = std::round(fb / z / o.disparity_step_px);
    z = steps > 0 ? fb / (steps * o.disparity_step_px)
                  : std::numeric_limits<double>::quiet_NaN();
  }
  return z;
}

}  // namespace

Status ApplySensorModel(const SensorModelOptions& o, std::uint64_t seed,
                        Frame* frame) {
  std::string why;
  if (!o.IsValid(&why)) return InvalidArgumentError("sensor model: " + why);
  if (!frame->IsConsistent() || !frame->intrinsics.IsValid()) {
    return InvalidArgumentError("sensor model: frame '" + frame->id +
                                "' is inconsistent or has no intrinsics");
  }
  if (!o.enabled) return Status::Ok();
  const CameraIntrinsics& k = frame->intrinsics;
  const double fb = k.fx_px * o.baseline_m;
  const std::size_t n = frame->size();
  std::vector<char> invalid(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const float z = frame->points[i].z();
    if (frame->IsValid(i) && (z < o.min_depth_m || z > o.max_depth_m)) {
      invalid[i] = 1;
    }
  }
  if (o.projector_shadows) MarkShadows(*frame, fb, &invalid);
  const auto& normals = frame->ground_truth.normals;
  const double min_cos = std::cos(o.max_incidence_rad);
  Rng rng(MixSeed(seed, 0x5e5));
  // With correlation the noise is one field of its own stream; iid noise
  // keeps its per-pixel draws from `rng` (the model's output before the
  // correlation option, byte for byte).
  const bool correlated = o.axial_noise && o.axial_noise_correlation_px > 0;
  std::vector<float> field;
  if (correlated) {
    Rng field_rng(MixSeed(seed, 0xc0e));
    field = CorrelatedNoise(frame->width, frame->height,
                            o.axial_noise_correlation_px, &field_rng);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!frame->IsValid(i)) continue;
    // One draw per valid pixel, always, so later effects do not depend on
    // which pixels earlier effects removed.
    const bool dropped = rng.Bernoulli(o.dropout_probability);
    if (normals.size() == n && o.max_incidence_rad < std::numbers::pi / 2) {
      const Eigen::Vector3f& p = frame->points[i];
      if (std::abs(normals[i].dot(p.normalized())) < min_cos) invalid[i] = 1;
    }
    if (dropped) invalid[i] = 1;
    if (invalid[i]) {
      Invalidate(i, frame);
      continue;
    }
    const int u = static_cast<int>(i % frame->width);
    const int v = static_cast<int>(i / frame->width);
    const double normal =
        correlated ? field[i] : (o.axial_noise ? rng.Normal() : 0.0);
    const double z = MeasureDepth(o, fb, frame->points[i].z(), normal);
    if (!(z > 0) || !std::isfinite(z)) {
      Invalidate(i, frame);
      continue;
    }
    frame->points[i] = k.BackProject(
        static_cast<float>(u), static_cast<float>(v), static_cast<float>(z));
  }
  // Dropped pixels can split a visible region into several mOSD parts.
  if (frame->ground_truth.part_labels) {
    SetMosdPartLabels(&frame->ground_truth);
  }
  return Status::Ok();
}

}  // namespace sg::synth
