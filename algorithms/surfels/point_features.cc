#include "algorithms/surfels/point_features.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "algorithms/core/simd_clones.h"
#include "algorithms/surfels/cie_lab.h"
#include "algorithms/surfels/fast_angles.h"
#include "algorithms/surfels/feature_rows.h"

namespace sg {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Eq. 3 for one offset (0, du), du > 0, of the forward half-window over one
// row: each unordered pixel pair is visited once, so the (symmetric) angle
// is computed once and added to both ends. Normals are in structure-of-
// arrays form with zeros and a zero weight at invalid pixels, so the loops
// have no branches and vectorise; cloned for AVX2 (dispatched at load time,
// no FMA, so both versions give the same bits).
SG_SIMD_CLONES void AccumulateSameRow(
    int u_begin, int u_end, std::size_t i0, std::size_t j0,
    const float* __restrict nx, const float* __restrict ny, const float* __restrict nz,
    const float* __restrict weight, float* __restrict sum, float* __restrict angle) {
  for (int u = u_begin; u < u_end; ++u) {
    const std::size_t i = i0 + u, j = j0 + u;
    const float d = nx[i] * nx[j] + ny[i] * ny[j] + nz[i] * nz[j];
    angle[u] = FastAcos(d) * (weight[i] * weight[j]);
  }
  // Separate loops: on the same row the ranges [i0 + u] and [j0 + u]
  // overlap, and each sum takes its i-side terms before its j-side ones.
  for (int u = u_begin; u < u_end; ++u) sum[i0 + u] += angle[u];
  for (int u = u_begin; u < u_end; ++u) sum[j0 + u] += angle[u];
}

// The same for an offset (dv, du) with dv > 0: the i-side (row v) and the
// j-side (row v + dv) are disjoint, so one loop adds to both (each sum
// receives its terms in the same order as with separate loops).
SG_SIMD_CLONES void AccumulateOtherRow(
    int u_begin, int u_end, const float* __restrict nxi, const float* __restrict nyi,
    const float* __restrict nzi, const float* __restrict wi, const float* __restrict nxj,
    const float* __restrict nyj, const float* __restrict nzj, const float* __restrict wj,
    float* __restrict sum_i, float* __restrict sum_j) {
  for (int u = u_begin; u < u_end; ++u) {
    const float d = nxi[u] * nxj[u] + nyi[u] * nyj[u] + nzi[u] * nzj[u];
    const float a = FastAcos(d) * (wi[u] * wj[u]);
    sum_i[u] += a;
    sum_j[u] += a;
  }
}

// The same-row pairs of radius 2 (offsets (0, 1) and (0, 2)) in one pass:
// a1[u], a2[u] = the angles of the pairs (u, u + 1), (u, u + 2); pairs
// reaching into the zero-weight pad columns right of the row (SoaRing) are
// +0, so a1[w - 1], a2[w - 2], a2[w - 1] = +0.
SG_SIMD_CLONES void SameRowAnglesRadius2(int u_begin, int u_end,
                                         const float* __restrict nx,
                                         const float* __restrict ny,
                                         const float* __restrict nz,
                                         const float* __restrict weight,
                                         float* __restrict a1,
                                         float* __restrict a2) {
  for (int u = u_begin; u < u_end; ++u) {
    const float d1 = nx[u] * nx[u + 1] + ny[u] * ny[u + 1] + nz[u] * nz[u + 1];
    a1[u] = FastAcos(d1) * (weight[u] * weight[u + 1]);
    const float d2 = nx[u] * nx[u + 2] + ny[u] * ny[u + 2] + nz[u] * nz[u + 2];
    a2[u] = FastAcos(d2) * (weight[u] * weight[u + 2]);
  }
}

// Their sums: sum[x] takes a1[x], a1[x - 1], a2[x], a2[x - 2] in this order,
// the order of AccumulateSameRow's loops for du = 1 then 2 (i side, j side);
// a1, a2 have zero pads left of the row, and +0 terms leave the sums' bits
// unchanged (the sums are >= +0).
SG_SIMD_CLONES void AddSameRowAngles(int x_begin, int x_end,
                                     const float* __restrict a1,
                                     const float* __restrict a2,
                                     float* __restrict sum) {
  for (int x = x_begin; x < x_end; ++x) {
    float s = sum[x];
    s += a1[x];
    s += a1[x - 1];
    s += a2[x];
    s += a2[x - 2];
    sum[x] = s;
  }
}

// The same for all five offsets (dv, -2 .. 2) of radius 2 (sigma 5, the
// paper's window) at once: each i-side sum takes its five terms in the
// order of the single-offset calls (du = -2 .. 2), with the row-v normals
// loaded once; the angles go to angle[k * stride + u], k = du + 2, for the
// j side (AddOtherRowAngles). The j rows are read at u - 2 .. u + 2: they
// carry two zero-weight columns on either side (SoaRing), whose pairs add
// +0, which leaves every sum's bits unchanged (the sums are >= +0), so each
// sum gets the same value as from the single-offset calls, which skip them.
SG_SIMD_CLONES void AnglesOtherRowRadius2(
    int u_begin, int u_end, const float* __restrict nxi,
    const float* __restrict nyi, const float* __restrict nzi,
    const float* __restrict wi, const float* __restrict nxj,
    const float* __restrict nyj, const float* __restrict nzj,
    const float* __restrict wj, float* __restrict sum_i, int stride,
    float* __restrict angle) {
  for (int u = u_begin; u < u_end; ++u) {
    const float xi = nxi[u], yi = nyi[u], zi = nzi[u], vi = wi[u];
    float s = sum_i[u];
    for (int k = 0; k < 5; ++k) {
      const int j = u + k - 2;
      const float d = xi * nxj[j] + yi * nyj[j] + zi * nzj[j];
      const float a = FastAcos(d) * (vi * wj[j]);
      s += a;
      angle[k * stride + u] = a;
    }
    sum_i[u] = s;
  }
}

// The j side of AnglesOtherRowRadius2: sum_j[x] += the angle of the pair
// (x - du, x) for du = -2 .. 2 in that order (the order of the single-offset
// calls). The angle rows have two zero columns on either side (pairs whose
// i side is outside the row), adding +0 as above.
SG_SIMD_CLONES void AddOtherRowAngles(int x_begin, int x_end,
                                      const float* __restrict angle, int stride,
                                      float* __restrict sum_j) {
  for (int x = x_begin; x < x_end; ++x) {
    float s = sum_j[x];
    for (int k = 0; k < 5; ++k) s += angle[k * stride + x - (k - 2)];
    sum_j[x] = s;
  }
}

// Eq. 3 of one finished row: the mean angle, 0 without valid neighbours,
// NaN at an invalid pixel. Clears the row's sums for their next use.
SG_SIMD_CLONES void BetaRow(int w, float* __restrict sum, const float* __restrict count,
                            const float* __restrict weight, float* __restrict beta) {
  for (int u = 0; u < w; ++u) {
    beta[u] = weight[u] > 0 ? (count[u] > 0 ? sum[u] / count[u] : 0.0f) : kNaN;
    sum[u] = 0.0f;
  }
}

// BetaRow over a row's valid ranges, NaN elsewhere (invalid pixels, whose
// sums are +0: every pair with an invalid pixel adds +0).
void BetaRanges(int w, const std::vector<PixelRange>& ranges, float* sum,
                const float* count, const float* weight, float* beta) {
  ForRangesAndGaps(
      w, ranges,
      [&](const PixelRange& r) {
        BetaRow(r.end - r.begin, sum + r.begin, count + r.begin,
                weight + r.begin, beta + r.begin);
      },
      [&](int begin, int end) { std::fill(beta + begin, beta + end, kNaN); });
}

// x where keep is all ones, +0 (bits 0) or `other` where it is 0: a select
// on the bits. GCC 12 turned the float selects of SoaNormalsAndGamma into
// masked stores, each behind a test-and-branch on the mask, in the AVX2
// clone (callgrind: 20.8 -> 15.4 instructions per pixel with bit selects).
inline float KeepOr(float x, std::uint32_t keep, std::uint32_t other_bits = 0) {
  return std::bit_cast<float>((std::bit_cast<std::uint32_t>(x) & keep) |
                              (other_bits & ~keep));
}

// Validity, SoA normals (zero, weight 0 where invalid) and Eq. 4, branch-
// free so it vectorises: the atan2 form of Eq. 4 equals acos of the cosine
// for unit vectors.
SG_SIMD_CLONES void SoaNormalsAndGamma(
    std::size_t n, const Eigen::Vector3f* __restrict points,
    const Eigen::Vector3f* __restrict normals, float* __restrict nx, float* __restrict ny,
    float* __restrict nz, float* __restrict weight, float* __restrict gamma,
    std::uint8_t* __restrict valid) {
  constexpr std::uint32_t kNaNBits = std::bit_cast<std::uint32_t>(kNaN);
  for (std::size_t i = 0; i < n; ++i) {
    const float px = points[i].x(), py = points[i].y(), pz = points[i].z();
    const float qx = normals[i].x(), qy = normals[i].y(), qz = normals[i].z();
    // & rather than && (no short-circuit): 15.4 against 17.7 instructions
    // per pixel in the AVX2 clone.
    const std::uint32_t ok = static_cast<std::uint32_t>(std::isfinite(px)) &
                             static_cast<std::uint32_t>(std::isfinite(py)) &
                             static_cast<std::uint32_t>(std::isfinite(pz)) &
                             static_cast<std::uint32_t>(std::isfinite(qx));
    const std::uint32_t keep = 0u - ok;
    const float cosine = (qx * px + (qy * py + qz * pz)) /
                         std::sqrt(px * px + (py * py + pz * pz));  // as Eigen's dot, norm;
    gamma[i] = KeepOr(FastAcos(cosine), keep, kNaNBits);
    nx[i] = KeepOr(qx, keep), ny[i] = KeepOr(qy, keep),
    nz[i] = KeepOr(qz, keep);
    weight[i] = KeepOr(1.0f, keep);
    valid[i] = static_cast<std::uint8_t>(ok);
  }
}

// Structure-of-arrays normals (zero, weight 0 where invalid) of the rows
// v - radius - 1 .. v + radius that Eq. 3's row v needs, in a ring of
// 2 radius + 2 rows (per thread, reused across frames): a frame-sized SoA
// copy was 4.9 MB written and read back per 640x480 frame. With each row's
// valid ranges.
class SoaRing {
 public:
  // Each row of each array has kPad zero columns (normal 0, weight 0) on
  // either side, so Eq. 3's radius-2 kernels need no border cases.
  static constexpr int kPad = 2;
  SoaRing(int w, int radius) : stride_(w + 2 * kPad), rows_(2 * radius + 2) {
    thread_local std::vector<float> buffer;
    thread_local std::vector<std::vector<PixelRange>> range_buffer;
    buffer.assign(4 * static_cast<std::size_t>(rows_) * stride_, 0.0f);
    if (range_buffer.size() < static_cast<std::size_t>(rows_))
      range_buffer.resize(rows_);
    data_ = buffer.data() + kPad;
    ranges_ = range_buffer.data();
  }
  float* nx(int v) { return Row(v); }
  float* ny(int v) { return Row(v) + stride_; }
  float* nz(int v) { return Row(v) + 2 * stride_; }
  float* weight(int v) { return Row(v) + 3 * stride_; }
  std::vector<PixelRange>& ranges(int v) { return ranges_[v % rows_]; }

 private:
  float* Row(int v) { return data_ + static_cast<std::size_t>(v % rows_) * 4 * stride_; }
  int stride_, rows_;
  float* data_;
  std::vector<PixelRange>* ranges_;
};

// Row v's gamma (Eq. 4), validity, valid ranges, Lab and SoA normals (into
// the ring). Lab only over the valid ranges (NaN elsewhere, as RgbToLab
// gives invalid pixels).
void PrepareRow(const Frame& frame, const NormalImage& normals, int v, SoaRing* soa,
                PointFeatures* out) {
  const int w = frame.width;
  const std::size_t i0 = static_cast<std::size_t>(v) * w;
  std::uint8_t* valid = out->valid.data() + i0;
  SoaNormalsAndGamma(w, frame.points.data() + i0, normals.normals.data() + i0,
                     soa->nx(v), soa->ny(v), soa->nz(v), soa->weight(v),
                     out->gamma_rad.data() + i0, valid);
  std::vector<PixelRange>& ranges = soa->ranges(v);
  ValidRanges(w, valid, &ranges);
  float* lab = out->lab.data()[i0].data();
  ForRangesAndGaps(
      w, ranges,
      [&](const PixelRange& r) {
        RgbToLab(r.end - r.begin, frame.colors.data() + i0 + r.begin,
                 valid + r.begin, lab + 3 * r.begin);
      },
      [&](int begin, int end) {
        std::fill(lab + 3 * begin, lab + 3 * end, kNaN);
      });
}

// The radius-2 kernels compute the angles of the pairs whose row-v pixel is
// in a valid range only; a pair with an invalid row-v pixel is +0. The sums
// of pixel x read the angles of row-v pixels x - 2 .. x + 2 and are updated
// for x within 2 pixels of a range only (further away every term is +0, and
// adding +0 leaves a sum's bits unchanged): so the angle rows must hold
// zeros in the kMargin columns either side of each range, where an earlier
// row's ranges may have left angles. Ranges are a block >= 2 kMargin
// apart, so the widened ranges of the sums do not overlap.
constexpr int kMargin = 4;
static_assert(kValidBlockPx >= 2 * kMargin);
void ZeroRangeMargins(int w, const std::vector<PixelRange>& ranges,
                      float* angle, std::size_t stride, int rows) {
  for (int k = 0; k < rows; ++k) {
    float* row = angle + k * stride;
    for (const PixelRange& r : ranges) {
      std::fill(row + std::max(0, r.begin - kMargin), row + r.begin, 0.0f);
      std::fill(row + r.end, row + std::min(w, r.end + kMargin), 0.0f);
    }
  }
}

// Eq. 3's per-pixel angle sums of rows v .. v + radius, in a ring.
struct SumRing {
  float* data;
  int w, rows;
  float* operator()(int v) const { return data + static_cast<std::size_t>(v % rows) * w; }
};

// Eq. 3's sums of row v's pairs with rows v .. v + radius (forward half-
// window), added to both ends' sums.
void AccumulateRow(int w, int h, int radius, int v, SoaRing* soa, const SumRing& sum_row,
                   float* angle) {
  float* sum_i = sum_row(v);
  const float *nx = soa->nx(v), *ny = soa->ny(v), *nz = soa->nz(v), *wi = soa->weight(v);
  // Radius 2: padded angle rows after the general loop's one row (see
  // ComputeRows): rows 0 .. 4 for the other-row blocks, 5 and 6 same-row.
  const std::size_t stride = static_cast<std::size_t>(w) + 4;
  float* padded = angle + w + 2;
  const std::vector<PixelRange>& ranges = soa->ranges(v);
  if (radius == 2) {
    // Over the valid ranges only (ZeroRangeMargins).
    ZeroRangeMargins(w, ranges, padded, stride, 7);
    float *a1 = padded + 5 * stride, *a2 = padded + 6 * stride;
    for (const PixelRange& r : ranges) {
      SameRowAnglesRadius2(r.begin, r.end, nx, ny, nz, wi, a1, a2);
      AddSameRowAngles(r.begin, std::min(w, r.end + 2), a1, a2, sum_i);
    }
  } else {
    for (int du = 1; du <= radius; ++du) {
      AccumulateSameRow(0, w - du, 0, du, nx, ny, nz, wi, sum_i, angle);
    }
  }
  for (int dv = 1; dv <= radius && v + dv < h; ++dv) {
    float* sum_j = sum_row(v + dv);
    const float *jx = soa->nx(v + dv), *jy = soa->ny(v + dv), *jz = soa->nz(v + dv);
    const float* wj = soa->weight(v + dv);
    if (radius == 2) {
      // One (dv, du = -2 .. 2) block, bit for bit as the five calls below.
      for (const PixelRange& r : ranges) {
        AnglesOtherRowRadius2(r.begin, r.end, nx, ny, nz, wi, jx, jy, jz, wj,
                              sum_i, w + 4, padded);
        AddOtherRowAngles(std::max(0, r.begin - 2), std::min(w, r.end + 2),
                          padded, w + 4, sum_j);
      }
      continue;
    }
    for (int du = -radius; du <= radius; ++du) {
      const int u_begin = std::max(0, -du), u_end = std::min(w, w - du);
      AccumulateOtherRow(u_begin, u_end, nx, ny, nz, wi, jx + du, jy + du, jz + du, wj + du,
                         sum_i, sum_j + du);
    }
  }
}

// Every output row by row: row v + radius is prepared (gamma, valid, Lab,
// SoA normals) just before row v's Eq. 3 pairs need it, so each input and
// output row is touched while it is in cache.
void ComputeRows(const Frame& frame, const NormalImage& normals, int radius,
                 PointFeatures* out, const std::function<void(int)>& row_done) {
  const int w = frame.width, h = frame.height;
  SoaRing soa(w, radius);
  // The sums of rows v .. v + radius only, in a ring (per thread, reused
  // across frames): processing row v adds its pairs to rows v .. v + radius,
  // so row v is complete after it and its slot is free for row v + radius + 1.
  // Every sum receives its terms in the same order as with frame-sized sums.
  const int ring = radius + 1;
  thread_local std::vector<float> sum_buffer, angle_buffer;
  sum_buffer.assign(static_cast<std::size_t>(ring) * w, 0.0f);
  // One angle row for the general loops, then (radius 2) seven rows of
  // w + 4 with two zero columns on either side: five for the other-row
  // blocks, two for the same-row pairs (AccumulateRow).
  angle_buffer.assign(static_cast<std::size_t>(w) + 7 * (static_cast<std::size_t>(w) + 4), 0.0f);
  const SumRing sum_row{sum_buffer.data(), w, ring};
  NeighbourCounts counts(w, radius);
  for (int v = 0; v < std::min(h, radius); ++v) {
    PrepareRow(frame, normals, v, &soa, out);
    counts.Add(soa.weight(v), soa.ranges(v));
  }
  // Row-major outer loop, offsets inner: the few rows an offset touches stay
  // in cache (offset-major order streams every array once per offset).
  for (int v = 0; v < h; ++v) {
    const bool add = v + radius < h;
    if (add) PrepareRow(frame, normals, v + radius, &soa, out);
    AccumulateRow(w, h, radius, v, &soa, sum_row, angle_buffer.data());
    const std::vector<PixelRange>& ranges = soa.ranges(v);
    const int drop = v - radius - 1;
    const float* count = counts.Next(
        soa.weight(v), ranges, add ? soa.weight(v + radius) : nullptr,
        soa.ranges(v + radius), drop >= 0 ? soa.weight(drop) : nullptr,
        soa.ranges(std::max(drop, 0)));
    BetaRanges(w, ranges, sum_row(v), count, soa.weight(v),
               out->beta_rad.data() + static_cast<std::size_t>(v) * w);
    if (row_done) row_done(v);
  }
}

}  // namespace

void ComputeLab(const Frame& frame, std::vector<Eigen::Vector3f>* lab) {
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
  lab->resize(frame.size());
  RgbToLab(frame.size(), frame.colors.data(), nullptr, lab->data()->data());
}

Status ComputePointFeatures(const Frame& frame, const NormalImage& normals,
                            int sigma_px, PointFeatures* out) {
  return ComputePointFeatures(frame, normals, sigma_px, out, nullptr);
}

Status ComputePointFeatures(const Frame& frame, const NormalImage& normals,
                            int sigma_px, PointFeatures* out,
                            const std::function<void(int)>& row_done) {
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
  out->valid.resize(n), out->gamma_rad.resize(n), out->beta_rad.resize(n), out->lab.resize(n);
  ComputeRows(frame, normals, sigma_px / 2, out, row_done);
  return Status::Ok();
}

}  // namespace sg
