#include "algorithms/normals/depth_noise_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <utility>

#include "algorithms/core/simd_clones.h"

namespace sg {
namespace {

constexpr int kMaxBins = 64;
constexpr std::size_t kMinBinSamples = 100;

// Per-thread buffers, reused across frames: three rows of depth (NaN where
// the point is invalid) and of inverse depth, and per direction (0: along
// rows, 1: along columns) the squared second differences (-1: no clean
// triplet) and, for the bins, their centre pixels' depths.
struct Buffers {
  std::vector<float> z[3], w[3];
  std::vector<float> squares[2];
  std::vector<float> centre_depth[2];
};
thread_local Buffers buffers;

// Row r's depth and inverse depth, NaN where Frame::IsValidPoint fails
// (computed without the short-circuit, so it vectorises).
SG_SIMD_CLONES void ExtractRow(int w, const float* __restrict xyz,
                               float* __restrict z, float* __restrict inv) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int u = 0; u < w; ++u) {
    const float x = xyz[3 * u], y = xyz[3 * u + 1], d = xyz[3 * u + 2];
    const int valid =
        int{std::isfinite(x)} & int{std::isfinite(y)} & int{std::isfinite(d)};
    z[u] = valid != 0 ? d : nan;
    inv[u] = valid != 0 ? 1.0f / d : nan;
  }
}

// Whether a and b are both valid and not a discontinuity (NaN fails).
inline bool Smooth(float a, float b, float factor) {
  return std::fabs(a - b) <= factor * std::min(a, b);
}

// The squared second differences of inverse depth along one row: out[u]
// for the triplet centred on u; -1 where it is not clean (an invalid point,
// a discontinuity) and at both ends.
SG_SIMD_CLONES void RowSquares(int w, const float* __restrict z,
                               const float* __restrict inv, float factor,
                               float* __restrict out) {
  out[0] = out[w - 1] = -1.0f;
  for (int u = 1; u + 1 < w; ++u) {
    const float d = inv[u - 1] - 2.0f * inv[u] + inv[u + 1];
    const int ok = int{Smooth(z[u - 1], z[u], factor)} &
                   int{Smooth(z[u], z[u + 1], factor)};
    out[u] = ok != 0 ? d * d : -1.0f;
  }
}

// The same along the columns, centred on row b (a above, c below).
SG_SIMD_CLONES void ColumnSquares(int w, const float* __restrict za,
                                  const float* __restrict zb,
                                  const float* __restrict zc,
                                  const float* __restrict ia,
                                  const float* __restrict ib,
                                  const float* __restrict ic, float factor,
                                  float* __restrict out) {
  for (int u = 0; u < w; ++u) {
    const float d = ia[u] - 2.0f * ib[u] + ic[u];
    const int ok =
        int{Smooth(za[u], zb[u], factor)} & int{Smooth(zb[u], zc[u], factor)};
    out[u] = ok != 0 ? d * d : -1.0f;
  }
}

struct Sums {
  double sum = 0.0;
  std::size_t count = 0, zeros = 0;
};

typedef float Float8 __attribute__((vector_size(32), aligned(4)));
typedef std::int32_t Int8 __attribute__((vector_size(32), aligned(4)));

// Sum and count of the squares in [0, limit] (the -1 markers fail), in
// 8 float lanes flushed to double per block of 1024 (a block's float sum
// errs by < 1e-4 relative).
SG_SIMD_CLONES Sums SumBelow(const float* __restrict s, std::size_t n,
                             float limit) {
  Sums total;
  constexpr std::size_t kBlock = 1024;
  const Float8 zero = {}, lim = zero + limit;
  for (std::size_t b = 0; b < n; b += kBlock) {
    const std::size_t e = std::min(n, b + kBlock);
    Float8 sum = zero;
    Int8 count = {}, zeros = {};
    std::size_t i = b;
    for (; i + 8 <= e; i += 8) {
      Float8 x;
      std::memcpy(&x, s + i, sizeof(x));
      const Int8 in = (x >= zero) & (x <= lim);  // lanes -1 (kept) or 0
      sum += (Float8)((Int8)x & in);
      count -= in;
      zeros -= (x == zero);
    }
    double block = 0.0;
    std::size_t kept = 0, exact = 0;
    for (int k = 0; k < 8; ++k)
      block += sum[k], kept += count[k], exact += zeros[k];
    for (; i < e; ++i) {
      const float x = s[i];
      const bool in = (x >= 0.0f) & (x <= limit);
      block += in ? x : 0.0f, kept += in, exact += x == 0.0f;
    }
    total.sum += block, total.count += kept, total.zeros += exact;
  }
  return total;
}

// Variance of a standard normal truncated to [-k, k].
double TruncatedNormalVariance(double k) {
  const double phi =
      std::exp(-0.5 * k * k) / std::sqrt(2.0 * 3.14159265358979323846);
  const double mass = std::erf(k / std::sqrt(2.0));
  return 1.0 - 2.0 * k * phi / mass;
}

// One direction's iterated clipping: the kept squares' sum and count, and
// the final limit.
struct Clipped {
  Sums kept;
  std::size_t candidates = 0;
  float limit = std::numeric_limits<float>::max();
};
Clipped Clip(const std::vector<float>& squares, double k) {
  Clipped c;
  Sums s = SumBelow(squares.data(), squares.size(), c.limit);
  c.candidates = s.count;
  // At most 50 rounds (it settles in about 5-10).
  for (int round = 0; round < 50 && s.count > 0; ++round) {
    const double variance = s.sum / static_cast<double>(s.count) /
                            (round == 0 ? 1.0 : TruncatedNormalVariance(k));
    const float next = static_cast<float>(k * k * variance);
    if (next == c.limit) break;
    c.limit = next;
    const Sums t = SumBelow(squares.data(), squares.size(), c.limit);
    const bool settled = t.count == s.count;
    s = t;
    if (settled) break;
  }
  c.kept = s;
  return c;
}

// The per-depth diagnostic: per bin, the mean of the two directions' c^2
// (or the one direction with enough samples).
void FillBins(const Buffers& b, const Clipped (&clipped)[2], float bin_width_m,
              double norm, std::vector<DepthNoiseBin>* bins) {
  double sum[2][kMaxBins] = {};
  std::size_t count[2][kMaxBins] = {};
  for (int d = 0; d < 2; ++d) {
    for (std::size_t i = 0; i < b.squares[d].size(); ++i) {
      const float x = b.squares[d][i];
      if (!(x >= 0.0f && x <= clipped[d].limit)) continue;
      const int k = std::min(
          kMaxBins - 1, static_cast<int>(b.centre_depth[d][i] / bin_width_m));
      sum[d][k] += x, ++count[d][k];
    }
  }
  for (int k = 0; k < kMaxBins; ++k) {
    double c2 = 0.0;
    int directions = 0;
    for (int d = 0; d < 2; ++d) {
      if (count[d][k] < kMinBinSamples / 2) continue;
      c2 += sum[d][k] / static_cast<double>(count[d][k]) / norm, ++directions;
    }
    const std::size_t n = count[0][k] + count[1][k];
    if (directions == 0 || n < kMinBinSamples) continue;
    bins->push_back({k * bin_width_m, (k + 1) * bin_width_m, n,
                     std::sqrt(c2 / directions)});
  }
}

// Fills the squares (and, with `depths`, their centre depths) of every
// block of three rows (rows r, r + 1, r + 2 for r = 0, row_stride, ...):
// the three rows' triplets along the rows and the middle row's along the
// columns.
void CollectSquares(const Frame& frame, const DepthNoiseOptions& o, bool depths,
                    Buffers* b) {
  const int w = frame.width, h = frame.height;
  const std::size_t ws = static_cast<std::size_t>(w);
  std::size_t blocks = 0;
  for (int r = 0; r + 2 < h; r += o.row_stride) ++blocks;
  b->squares[0].resize(3 * blocks * ws), b->squares[1].resize(blocks * ws);
  for (int d = 0; d < 2; ++d)
    b->centre_depth[d].resize(depths ? b->squares[d].size() : 0);
  for (int k = 0; k < 3; ++k) b->z[k].resize(w), b->w[k].resize(w);
  std::size_t block = 0;
  for (int r = 0; r + 2 < h; r += o.row_stride, ++block) {
    for (int k = 0; k < 3; ++k) {
      const float* xyz =
          frame.points[static_cast<std::size_t>(r + k) * w].data();
      ExtractRow(w, xyz, b->z[k].data(), b->w[k].data());
      const std::size_t at = (3 * block + k) * ws;
      RowSquares(w, b->z[k].data(), b->w[k].data(), o.max_depth_change_factor,
                 &b->squares[0][at]);
      if (depths)
        std::copy(b->z[k].begin(), b->z[k].end(), &b->centre_depth[0][at]);
    }
    ColumnSquares(w, b->z[0].data(), b->z[1].data(), b->z[2].data(),
                  b->w[0].data(), b->w[1].data(), b->w[2].data(),
                  o.max_depth_change_factor, &b->squares[1][block * ws]);
    if (depths)
      std::copy(b->z[1].begin(), b->z[1].end(),
                &b->centre_depth[1][block * ws]);
  }
}

}  // namespace

bool DepthNoiseOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(max_depth_change_factor > 0))
    return fail("depth noise: max_depth_change_factor must be > 0");
  if (row_stride < 3) return fail("depth noise: row_stride must be >= 3");
  if (min_samples < 2) return fail("depth noise: min_samples must be >= 2");
  if (!(clip_sigmas > 1 && clip_sigmas <= 100))
    return fail("depth noise: clip_sigmas must be in (1, 100]");
  if (!(bin_width_m >= 0 && std::isfinite(bin_width_m)))
    return fail("depth noise: bin_width_m must be >= 0 (0: no bins)");
  return true;
}

Status EstimateDepthNoise(const Frame& frame, const DepthNoiseOptions& options,
                          DepthNoiseEstimate* estimate) {
  std::string why;
  if (!options.IsValid(&why)) return InvalidArgumentError(why);
  if (!frame.IsConsistent()) {
    return InvalidArgumentError("depth noise: frame '" + frame.id +
                                "' sizes disagree");
  }
  *estimate = DepthNoiseEstimate{};
  DepthNoiseEstimate& e = *estimate;
  Buffers& b = buffers;
  const bool bins = options.bin_width_m > 0;
  for (int d = 0; d < 2; ++d) b.squares[d].clear();
  if (frame.width >= 3 && frame.height >= 3)
    CollectSquares(frame, options, bins, &b);
  const double k = options.clip_sigmas;
  // A kept mean square over c^2: 6 (the second difference of iid noise)
  // times the truncated normal's variance.
  const double norm = 6.0 * TruncatedNormalVariance(k);
  const Clipped clipped[2] = {Clip(b.squares[0], k), Clip(b.squares[1], k)};
  const std::size_t per_direction =
      static_cast<std::size_t>(options.min_samples) / 2;
  e.candidates = clipped[0].candidates + clipped[1].candidates;
  e.samples = clipped[0].kept.count + clipped[1].kept.count;
  char line[240];
  if (clipped[0].kept.count < per_direction ||
      clipped[1].kept.count < per_direction) {
    std::snprintf(
        line, sizeof(line),
        "depth noise: no estimate for frame '%.60s': %zu / %zu clean second "
        "differences along rows / columns (< %zu each; tiny, invalid or "
        "all-edge "
        "frame)",
        frame.id.c_str(), clipped[0].kept.count, clipped[1].kept.count,
        per_direction);
    e.message = line;
    return Status::Ok();
  }
  // A square window's plane fit sees both directions alike: c^2 is the
  // mean of theirs (raw Kinect depth is smoother along its rows, the
  // projector's epipolar lines).
  double c2[2];
  for (int d = 0; d < 2; ++d) {
    c2[d] =
        clipped[d].kept.sum / static_cast<double>(clipped[d].kept.count) / norm;
  }
  e.ok = true;
  e.axial_noise_per_m = std::sqrt(0.5 * (c2[0] + c2[1]));
  e.row_noise_per_m = std::sqrt(c2[0]), e.column_noise_per_m = std::sqrt(c2[1]);
  e.zero_fraction =
      static_cast<double>(clipped[0].kept.zeros + clipped[1].kept.zeros) /
      static_cast<double>(e.samples);
  if (bins) FillBins(b, clipped, options.bin_width_m, norm, &e.bins);
  std::snprintf(
      line, sizeof(line),
      "depth noise: axial noise %.3e /m (sigma_z = c z^2; rows %.3e, columns "
      "%.3e) "
      "from %zu of %zu clean second differences of 1/z (%.0f %% zero)",
      e.axial_noise_per_m, e.row_noise_per_m, e.column_noise_per_m, e.samples,
      e.candidates, 100.0 * e.zero_fraction);
  e.message = line;
  return Status::Ok();
}

}  // namespace sg
