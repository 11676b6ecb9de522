#include "algorithms/surfels/point_features.h"

#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "algorithms/surfels/fast_angles.h"

namespace sg {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Eq. 3 for one offset (dv, du) of the forward half-window over one row:
// each unordered pixel pair is visited once, so the (symmetric) angle is
// computed once and added to both ends. Normals are in structure-of-arrays
// form with zeros and a zero weight at invalid pixels, so the loops have no
// branches and vectorise; cloned for AVX2 (dispatched at load time, no FMA,
// so both versions give the same bits).
__attribute__((target_clones("avx2", "default"))) void AccumulateOffset(
    int u_begin, int u_end, std::size_t i0, std::size_t j0,
    const float* __restrict nx, const float* __restrict ny, const float* __restrict nz,
    const float* __restrict weight, float* __restrict sum, float* __restrict count,
    float* __restrict angle, float* __restrict pair) {
  for (int u = u_begin; u < u_end; ++u) {
    const std::size_t i = i0 + u, j = j0 + u;
    const float d = nx[i] * nx[j] + ny[i] * ny[j] + nz[i] * nz[j];
    const float p = weight[i] * weight[j];
    pair[u] = p;
    angle[u] = FastAcos(d) * p;
  }
  // Separate loops: on the same row (dv = 0) the ranges [i0 + u] and
  // [j0 + u] overlap.
  for (int u = u_begin; u < u_end; ++u) {
    sum[i0 + u] += angle[u];
    count[i0 + u] += pair[u];
  }
  for (int u = u_begin; u < u_end; ++u) {
    sum[j0 + u] += angle[u];
    count[j0 + u] += pair[u];
  }
}

void ComputeBeta(int w, int h, int radius, const float* nx, const float* ny,
                 const float* nz, const float* weight, std::vector<float>* beta) {
  const std::size_t n = static_cast<std::size_t>(w) * h;
  // Per-thread accumulators reused across frames (no allocation and page
  // faults per call); cleared, since every pixel accumulates into them.
  thread_local std::vector<float> sum_buffer, count_buffer, angle_buffer, pair_buffer;
  sum_buffer.assign(n, 0.0f), count_buffer.assign(n, 0.0f);
  angle_buffer.resize(w), pair_buffer.resize(w);
  float* sum = sum_buffer.data();
  float* count = count_buffer.data();
  // Row-major outer loop, offsets inner: the few rows an offset touches stay
  // in cache (offset-major order streams every array once per offset).
  for (int v = 0; v < h; ++v) {
    const std::size_t i0 = static_cast<std::size_t>(v) * w;
    for (int dv = 0; dv <= radius && v + dv < h; ++dv) {
      for (int du = -radius; du <= radius; ++du) {
        if (dv == 0 && du <= 0) continue;  // forward half of the window only
        const int u_begin = std::max(0, -du), u_end = std::min(w, w - du);
        const std::size_t j0 = i0 + static_cast<std::size_t>(dv) * w + du;
        AccumulateOffset(u_begin, u_end, i0, j0, nx, ny, nz, weight, sum, count,
                         angle_buffer.data(), pair_buffer.data());
      }
    }
  }
  beta->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    (*beta)[i] = weight[i] > 0 ? (count[i] > 0 ? sum[i] / count[i] : 0.0f) : kNaN;
  }
}

}  // namespace

void ComputeLab(const Frame& frame, std::vector<Eigen::Vector3f>* lab) {
  // Rgb8 is three packed bytes, so the colours are an 8UC3 image as they are.
  static_assert(sizeof(Rgb8) == 3);
  cv::Mat rgb(frame.height, frame.width, CV_8UC3,
              const_cast<Rgb8*>(frame.colors.data()));
  cv::Mat lab8;
  cv::cvtColor(rgb, lab8, cv::COLOR_RGB2Lab);
  lab->resize(frame.size());
  const std::uint8_t* src = lab8.ptr<std::uint8_t>(0);
  for (std::size_t i = 0; i < frame.size(); ++i, src += 3) {
    (*lab)[i] = {src[0] * (100.0f / 255.0f), src[1] - 128.0f, src[2] - 128.0f};
  }
}

Status ComputePointFeatures(const Frame& frame, const NormalImage& normals,
                            int sigma_px, PointFeatures* out) {
  if (!frame.IsConsistent() || normals.width != frame.width ||
      normals.height != frame.height || normals.normals.size() != frame.size()) {
    return InvalidArgumentError("point features: normals of frame '" +
                                frame.id + "' do not match its size");
  }
  if (sigma_px < 3 || sigma_px % 2 == 0) {
    return InvalidArgumentError("point features: sigma_px must be odd and >= 3");
  }
  const int w = frame.width, h = frame.height;
  const std::size_t n = frame.size();
  out->width = w;
  out->height = h;
  out->valid.assign(n, 0);
  out->gamma_rad.assign(n, kNaN);
  // Structure-of-arrays normals, per-thread and reused across frames.
  thread_local std::vector<float> nx_buffer, ny_buffer, nz_buffer, weight_buffer;
  nx_buffer.assign(n, 0.0f), ny_buffer.assign(n, 0.0f), nz_buffer.assign(n, 0.0f);
  weight_buffer.assign(n, 0.0f);
  float *nx = nx_buffer.data(), *ny = ny_buffer.data(), *nz = nz_buffer.data(),
        *weight = weight_buffer.data();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = frame.points[i];
    const Eigen::Vector3f& nn = normals.normals[i];
    if (!Frame::IsValidPoint(p) || !std::isfinite(nn.x())) continue;
    out->valid[i] = 1;
    nx[i] = nn.x(), ny[i] = nn.y(), nz[i] = nn.z();
    weight[i] = 1.0f;
    // Eq. 4: the atan2 form equals acos of the cosine for unit vectors.
    out->gamma_rad[i] = FastAcos(nn.dot(p) / p.norm());
  }
  ComputeBeta(w, h, sigma_px / 2, nx, ny, nz, weight, &out->beta_rad);
  ComputeLab(frame, &out->lab);
  for (std::size_t i = 0; i < n; ++i) {
    if (!out->valid[i]) out->lab[i].setConstant(kNaN);
  }
  return Status::Ok();
}

}  // namespace sg
