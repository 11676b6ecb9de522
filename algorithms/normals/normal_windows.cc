// The covariance pass of EstimateOrganizedNormals (normal_rows.h): per
// output row, the depth discontinuities, the integral rows of the moments
// and the depth-dependent box sums, streamed over the frame in one pass.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "algorithms/core/simd_clones.h"
#include "algorithms/normals/normal_rows.h"

namespace sg::normals_detail {
namespace {

// Zeroth, first and second moments of the valid points of a region. Sums
// are double: over a 640x480 frame, float loses the millimetre differences
// the covariance of a small window depends on (the integral of x^2 reaches
// ~1e3 m^2 while a window's scatter is ~1e-6 m^2). Per cell (integral
// column) X, Y, Z, YZ | XX, XY, XZ, YY as two 4-wide vectors in 64 bytes,
// one cache line (one AVX2 op each, two SSE2 ops), and ZZ, N in a 16-byte
// side cell of a separate array, so a window's count (N: small integers,
// exact in double) is known from its four side cells before the moments
// are loaded. Per channel the operations and their order are those of a
// scalar loop, so every clone gives the same bits. (Session 8: the 80-byte
// N X Y Z | XX XY XZ YY | YZ ZZ cells straddled cache lines, and session 7
// kept an integer count integral beside them. One 8-wide vector instead of
// the two halves: GCC 12 lowers its shuffles through the stack in the AVX2
// clone, 48 -> 78 instructions per pixel of BuildIntegralRow.)
typedef double Double8 __attribute__((vector_size(64)));
typedef double Double4 __attribute__((vector_size(32)));
struct alignas(64) MomentCell {
  Double4 lo;  // X, Y, Z, YZ
  Double4 hi;  // XX, XY, XZ, YY
};
static_assert(sizeof(MomentCell) == 64 && alignof(MomentCell) == 64);
typedef double SideVector __attribute__((vector_size(16)));
struct alignas(16) SideCell {
  SideVector v;  // ZZ, N
};
typedef float Float8 __attribute__((vector_size(32)));

// Integral row r (sums over pixel rows < r, columns < c at index c) from
// pixel row r - 1 (PointRow's {x, y, z, 1} per pixel, zeros where invalid)
// and integral row r - 1; index 0 of both rows is zero. The low lanes are
// the product {1, 1, 1, y} * {x, y, z, z} (x * 1.0 is exact, so the first
// moments' bits are those of adding x itself), the high ones
// {x, x, x, y} * {x, y, z, y}, the side cell's {z, 1} * {z, 1} (or zeros).
// `next_xyz`: the next points row to be read for the first time (w xyz;
// the one DepthRow reads next), asked for from memory in this loop's
// shadow (session 9: the frame is beyond the L2, and the strided loads of
// a row's first touch were ~45 % of their pass's samples; prefetches
// spread over this scalar loop cost less than a burst of them before it).
SG_SIMD_CLONES void BuildIntegralRow(int w, const double* __restrict points4,
                                     const MomentCell* __restrict above,
                                     MomentCell* __restrict cur,
                                     const SideCell* __restrict side_above,
                                     SideCell* __restrict side_cur, const float* next_xyz) {
  cur[0] = MomentCell{}, side_cur[0] = SideCell{};
  Double4 r_lo = {}, r_hi = {};
  SideVector r_side = {};
  const auto step = [&](int u) __attribute__((always_inline)) {
    Double4 q;
    std::memcpy(&q, points4 + 4 * u, sizeof(q));
    r_lo += __builtin_shufflevector(q, q, 3, 3, 3, 1) * __builtin_shufflevector(q, q, 0, 1, 2, 2);
    r_hi += __builtin_shufflevector(q, q, 0, 0, 0, 1) * __builtin_shufflevector(q, q, 0, 1, 2, 1);
    r_side += __builtin_shufflevector(q, q, 2, 3) * SideVector{q[2], 1.0};  // z * z, valid
    cur[u + 1].lo = r_lo + above[u + 1].lo;
    cur[u + 1].hi = r_hi + above[u + 1].hi;
    side_cur[u + 1].v = r_side + side_above[u + 1].v;
  };
  // One 48-byte step of next_xyz per 4 pixels: every cache line at least once.
  int u = 0;
  for (; u + 4 <= w; u += 4) {
    __builtin_prefetch(next_xyz + 3 * u, 0, 3);
    step(u), step(u + 1), step(u + 2), step(u + 3);
  }
  if (u < w) __builtin_prefetch(next_xyz + 3 * u, 0, 3);
  for (; u < w; ++u) step(u);
}

// The points of a pixel row for BuildIntegralRow, vectorised across pixels:
// {x, y, z, 1} in double for a valid point, zeros for an invalid one (one
// non-finite x or y would poison every later sum of the integral;
// Frame::IsValidPoint without the short-circuit). (Session 8: inside
// BuildIntegralRow's scalar loop, the checks and conversions were half of
// its instructions.)
SG_SIMD_CLONES void PointRow(int w, const float* __restrict xyz, double* __restrict points4) {
  for (int u = 0; u < w; ++u) {
    const float x = xyz[3 * u], y = xyz[3 * u + 1], z = xyz[3 * u + 2];
    const int ok = int{std::isfinite(x)} & int{std::isfinite(y)} & int{std::isfinite(z)};
    points4[4 * u] = ok != 0 ? x : 0.0;
    points4[4 * u + 1] = ok != 0 ? y : 0.0;
    points4[4 * u + 2] = ok != 0 ? z : 0.0;
    points4[4 * u + 3] = ok != 0 ? 1.0 : 0.0;
  }
}

// The depths of a pixel row for its edge mask, z as it is, NaN or not (the
// jumps compare the raw depths). The row's first touch: the masks run
// max_half rows ahead of the integral rows (IntegralRows), so PointRow
// reads the same points from cache later. (Session 9 first folded this
// pass into PointRow; once the masks ran ahead, the two could not share
// a pass.)
SG_SIMD_CLONES void DepthRow(int w, const float* __restrict xyz, float* __restrict depths) {
  for (int u = 0; u < w; ++u) depths[u] = xyz[3 * u + 2];
}

// The integral rows (see BuildIntegralRow) kept in a ring of
// 2 * max_half + 2 rows: the windows of output row v need integral rows
// v - half and v + half + 1 only, so the ring covers every window of row v
// once rows up to v + max_half + 1 are built. It stays in cache, unlike a
// full 22 MB integral image of nine double channels. The edge masks of the
// pixel rows are formed from their depths (DepthRow; a mask's jumps need
// the depths of its row and the next), and the masks of the last
// 2 * max_half + 1 pixel rows are kept in a ring of their own (no
// frame-sized mask), which covers the rows v - max_half .. v + max_half
// that output row v's edge distances need. The masks run max_half rows
// ahead of output row v, the integral rows only as far as row v's largest
// half-size (BuildUpTo), and the ring's slots are handed out last freed,
// first taken (ReleaseBelow): on real frames most half-sizes are 2-3 of 6,
// so ~max_half + 5 slots are live instead of all 14 cycling (session 9:
// the ring, ~0.7 MB, nearly fills a 1 MB L2; building just in time alone,
// with slot r % ring, moved the misses from the reads to the writes). The
// same rows are built in the same order either way, so the bits do not
// depend on how far ahead they are or where they are kept.
class IntegralRows {
 public:
  IntegralRows(const Frame& frame, float depth_change_factor, int max_half)
      : frame_(frame), factor_(depth_change_factor), stride_(frame.width + 1),
        ring_(2 * max_half + 2), mask_ring_(2 * max_half + 1) {
    const std::size_t cells = static_cast<std::size_t>(ring_) * stride_;
    // Per-thread buffers reused across frames: no allocation per call.
    thread_local std::vector<MomentCell> moments;
    thread_local std::vector<SideCell> sides;
    thread_local std::vector<std::uint8_t> masks;
    moments.resize(std::max(moments.size(), cells));
    sides.resize(std::max(sides.size(), cells));
    // The mask ring, then 2 rows: the down and up jumps of a row.
    const std::size_t w = frame.width;
    masks.assign((mask_ring_ + 2) * w, 0);
    moments_ = moments.data(), sides_ = sides.data();
    masks_ = masks.data();
    down_ = masks_ + mask_ring_ * w;
    up_ = down_ + w;  // up: the row above's down jumps
    thread_local std::vector<float> depths;
    depths.resize(2 * w);
    z_ = depths.data(), z_below_ = z_ + w;
    thread_local std::vector<double> points4;
    points4.resize(4 * w);
    points4_ = points4.data();
    // Every slot free, the lowest on top; then integral row 0 (zeros).
    thread_local std::vector<int> slot_of_row, free_slots;
    slot_of_row.resize(frame.height + 1);
    free_slots.resize(ring_);
    for (int k = 0; k < ring_; ++k) free_slots[k] = ring_ - 1 - k;
    slot_of_row_ = slot_of_row.data(), free_slots_ = free_slots.data(), free_count_ = ring_;
    slot_of_row_[0] = free_slots_[--free_count_];
    std::fill(MomentRow(0), MomentRow(0) + stride_, MomentCell{});
    std::fill(SideRow(0), SideRow(0) + stride_, SideCell{});
  }

  // Integral rows below `row` are read no more: their slots are reused
  // first (last freed, first taken), so a frame whose half-sizes stay
  // small touches only the few slots its live rows need, not the whole
  // ring.
  void ReleaseBelow(int row) {
    for (; released_ < std::min(row, built_); ++released_) {
      free_slots_[free_count_++] = slot_of_row_[released_];
    }
  }

  // Builds the edge masks of pixel rows up to `row` (inclusive, < height).
  void BuildMasksUpTo(int row) {
    const int w = frame_.width, h = frame_.height;
    for (; masks_built_ <= row; ++masks_built_) {
      const int m = masks_built_;
      if (m == 0) DepthRow(w, PointsOfRow(0), z_below_);
      std::swap(z_, z_below_);  // z_: row m
      if (m + 1 < h) DepthRow(w, PointsOfRow(m + 1), z_below_);
      EdgeMaskOfRow(w, z_, m + 1 < h ? z_below_ : nullptr, factor_, up_, down_, Mask(m));
      std::swap(down_, up_);
    }
  }
  // Builds integral rows up to `row` (inclusive, <= height). PointRow runs
  // one pixel row ahead of the integral, and each integral row asks for the
  // points row DepthRow reads next (its first touch).
  void BuildUpTo(int row) {
    const int w = frame_.width, h = frame_.height;
    for (; built_ < row; ++built_) {
      const int r = built_ + 1;  // from pixel row r - 1
      if (r == 1) PointRow(w, PointsOfRow(0), points4_);
      slot_of_row_[r] = free_slots_[--free_count_];
      BuildIntegralRow(w, points4_, MomentRow(r - 1), MomentRow(r), SideRow(r - 1), SideRow(r),
                       PointsOfRow(std::min(masks_built_ + 1, h - 1)));
      if (r < h) PointRow(w, PointsOfRow(r), points4_);
    }
  }
  // Integral row r (must be in the ring).
  MomentCell* MomentRow(int r) const { return moments_ + Offset(r); }
  SideCell* SideRow(int r) const { return sides_ + Offset(r); }
  // The edge mask of pixel row v (one of the last 2 * max_half + 1 built).
  const std::uint8_t* MaskRow(int v) const { return Mask(v); }

 private:
  std::uint8_t* Mask(int v) const {
    return masks_ + static_cast<std::size_t>(v % mask_ring_) * frame_.width;
  }
  std::size_t Offset(int r) const { return static_cast<std::size_t>(slot_of_row_[r]) * stride_; }
  const float* PointsOfRow(int v) const {
    return frame_.points.data()->data() + 3 * static_cast<std::size_t>(v) * frame_.width;
  }

  const Frame& frame_;
  float factor_;
  int stride_, ring_, mask_ring_;
  MomentCell* moments_;
  SideCell* sides_;
  std::uint8_t *masks_, *down_, *up_;
  // The depths of pixel rows m and m + 1 while the mask of row m is
  // formed: the edge mask of a pixel row is 1 at both pixels of every
  // 4-neighbour pair across a depth discontinuity (up_ holds row m - 1's
  // down jumps).
  float *z_, *z_below_;
  double* points4_;  // PointRow's output for the next row to integrate
  // The ring's slot of each integral row, and a stack of the free slots.
  int *slot_of_row_, *free_slots_;
  int free_count_;
  int built_ = 0;        // integral rows 0 .. built_ are built
  int released_ = 0;     // integral rows < released_ are free
  int masks_built_ = 0;  // the masks of pixel rows < masks_built_ are built
};

// Everything one output row v needs: for each half-size h up to the row's
// largest the integral rows bounding the window rows
// [max(0, v - h), min(height - 1, v + h)].
struct RowWindows {
  int width = 0;
  int min_half = 1, max_half = 1;
  float radius_px_at_1m = 0;
  float noise_px2_per_m = 0;  // (k + 1/2)^2 per metre of depth; 0: off
  // min_count[h]: a window of half-size h needs more than this many valid
  // points, max(3, min_valid_fraction * (2h + 1)^2) (double, as compared).
  double min_count[kMaxHalfWindowPx + 1];
  const MomentCell* top[kMaxHalfWindowPx + 1];
  const MomentCell* bottom[kMaxHalfWindowPx + 1];
  const SideCell* side_top[kMaxHalfWindowPx + 1];
  const SideCell* side_bottom[kMaxHalfWindowPx + 1];
  // inv_count[n] = 1.0 / n for n in [1, (2 max_half + 1)^2] (the same
  // correctly rounded division as per window).
  const double* inv_count = nullptr;
};

// Per-row scratch, one array per quantity so the eigenvector step runs
// over contiguous arrays and vectorises across the pixels of the row: the
// window covariance (a b c / b d e / c e f) and whether the pixel has a
// clean, dense window.
struct RowScratch {
  // 4 w floats (a b c d per pixel), then 2 w (e f per pixel): one vector
  // conversion and one store each per window (RowNormalsFromCovariance).
  std::vector<float> cov;
  std::vector<float> has_window;   // 0/1 as float: mixing bytes and floats stops GCC
  std::vector<float> normal;       // 3 arrays of `width`: x, y, z (NaN: no normal)
  // The window half-size: > 0 clean, 0 invalid point, -1 no clean window.
  std::vector<std::int32_t> half;
  std::vector<std::uint8_t> edge_distance;  // EdgeDistances (w + w + 2 max_half)
  void Resize(int w, int max_half) {
    cov.resize(6 * static_cast<std::size_t>(w));
    has_window.resize(w);
    normal.resize(3 * static_cast<std::size_t>(w));
    half.resize(w);
    edge_distance.resize(2 * static_cast<std::size_t>(w) + 2 * max_half);
  }
};

// Pass 0 of an output row, vectorised across pixels: the depth-dependent
// half-size round(max(radius_px_at_1m / z, sqrt(noise_px2_per_m * z) - 1/2))
// clamped to [min_half, max_half] (round-half-up of a positive value,
// = lround here, without a libm call), 0 where the point is invalid. The
// clamp is done in float before the conversion (the same integer for every
// finite quotient, and no out-of-range conversion for a depth near 0).
// noise_px2_per_m = 0 (no noise-adaptive window) gives -1/2 for the second
// term, so the metric window's bits are unchanged.
SG_SIMD_CLONES void RowHalfSizes(int w, const float* __restrict xyz, float radius_px_at_1m,
                                 float noise_px2_per_m, int min_half, int max_half,
                                 std::int32_t* __restrict half) {
  const float lo = static_cast<float>(min_half), hi = static_cast<float>(max_half);
  for (int u = 0; u < w; ++u) {
    const float x = xyz[3 * u], y = xyz[3 * u + 1], z = xyz[3 * u + 2];
    // Frame::IsValidPoint without the short-circuit, so it vectorises.
    const int valid = int{std::isfinite(x)} & int{std::isfinite(y)} & int{std::isfinite(z)};
    const float noise_half = std::sqrt(std::max(noise_px2_per_m * z, 0.0f)) - 0.5f;
    const float q = std::min(std::max(std::max(radius_px_at_1m / z, noise_half) + 0.5f, lo), hi);
    half[u] = valid != 0 ? static_cast<std::int32_t>(q) : 0;
  }
}

// The largest half-size of a row after LimitHalvesByEdges, at least 0:
// how far below the row its windows read the integral rows.
SG_SIMD_CLONES int LargestHalf(int w, const std::int32_t* __restrict half) {
  std::int32_t largest = 0;
  for (int u = 0; u < w; ++u) largest = std::max(largest, half[u]);
  return largest;
}

// The integral rows of one run of pixels with the same half-size, and
// the row's covariance scratch.
struct RunWindows {
  const MomentCell *top, *bottom;
  const SideCell *side_top, *side_bottom;
  double min_count;
  const double* inv_count;
  float *cov_abcd, *cov_ef, *has;
};

// The window of pixel u over columns [u0, u1) of the run's rows: when it
// holds enough valid points, its moments and their covariance into the
// scratch and has[u] = 1 (0 otherwise). Inlined into WindowSums' loops,
// so each loop's column arithmetic is simplified on its own.
__attribute__((always_inline)) inline void Window(const RunWindows& r, int u, int u0, int u1) {
  r.has[u] = 0.0f;
  // ZZ and the count of valid points of the window (an exact integer).
  const SideVector side = ((r.side_bottom[u1].v - r.side_top[u1].v) - r.side_bottom[u0].v) +
                          r.side_top[u0].v;
  if (side[1] < r.min_count) return;
  const int n = static_cast<int>(side[1]);
  // Box sum of the window, ((d - b) - c) + a per channel (a whole cell as
  // one vector: one load and one op per step in the AVX-512 clone; GCC
  // splits it into the two halves in the others).
  Double8 a, b, c, d;
  std::memcpy(&a, r.top + u0, sizeof(a)), std::memcpy(&b, r.top + u1, sizeof(b));
  std::memcpy(&c, r.bottom + u0, sizeof(c)), std::memcpy(&d, r.bottom + u1, sizeof(d));
  const Double8 m = ((d - b) - c) + a;
  // The covariance (double for the subtraction, the result float), all six
  // entries in one 8-wide vector (lanes 6, 7 unused): the moments over N,
  // {mx, my, mz, YZ/N, XX/N, XY/N, XZ/N, YY/N} and ZZ/N, then XX, XY, XZ,
  // YY, YZ, ZZ over N minus the products of the means (x*x, x*y, x*z, y*y,
  // y*z, z*z), lane by lane as scalar code would. (Session 9: one 8-wide
  // multiply, subtract and conversion in the AVX-512 clone instead of a
  // 4-wide and a 2-wide one each: WindowSums 33 -> 26 % of the stage's perf
  // samples; the AVX2 clone, which splits them, +0.3 M instructions a frame.)
  const double inv = r.inv_count[n];  // = 1.0 / n
  const Double8 mean = m * inv;
  const Double8 second = __builtin_shufflevector(mean, Double8{side[0] * inv}, 4, 5, 6, 7, 3, 8,
                                                 8, 8);
  const Double8 k = second - __builtin_shufflevector(mean, mean, 0, 0, 0, 1, 1, 2, 0, 0) *
                                 __builtin_shufflevector(mean, mean, 0, 1, 2, 1, 2, 2, 0, 0);
  // Each lane rounded to float as a scalar conversion would.
  const Float8 cov = __builtin_convertvector(k, Float8);
  std::memcpy(r.cov_abcd + 4 * u, &cov, 4 * sizeof(float));
  std::memcpy(r.cov_ef + 2 * u, reinterpret_cast<const char*>(&cov) + 4 * sizeof(float),
              2 * sizeof(float));
  r.has[u] = 1.0f;
}

// Pass 1 of an output row (scalar: each pixel has its own window): for a
// pixel with a clean window (the half-size of pass 0 limited by the edge
// distances, LimitHalvesByEdges) and enough valid points, the moments of
// the window and their covariance, into the row's covariance scratch
// (only for pixels with a window; pass 2 masks the stale values of the
// others with has_window). Pixels with no clean window at the smallest half-size
// are appended to `near_edge` (raster order; their normal is NaN until
// NearEdgeFill copies one from a neighbour). Run by run of equal
// half-sizes (most neighbours share theirs): a run's integral rows are
// looked up once, and the windows clear of the row's ends need no clamps
// (session 8: 75 -> 50 instructions per window in the AVX2 clone).
SG_SIMD_CLONES void WindowSums(const RowWindows& g, std::size_t row, RowScratch* s,
                               std::vector<std::size_t>* near_edge) {
  const int w = g.width;
  RunWindows r;
  r.cov_abcd = s->cov.data(), r.cov_ef = r.cov_abcd + 4 * static_cast<std::size_t>(w);
  r.has = s->has_window.data(), r.inv_count = g.inv_count;
  const std::int32_t* __restrict halves = s->half.data();
  for (int u = 0; u < w;) {
    const int half = halves[u];
    int end = u + 1;
    while (end < w && halves[end] == half) ++end;
    if (half <= 0) {  // 0: invalid point, < 0: no clean window
      for (int k = u; k < end; ++k) r.has[k] = 0.0f;
      if (half < 0) {
        for (int k = u; k < end; ++k) near_edge->push_back(row + k);
      }
      u = end;
      continue;
    }
    r.top = g.top[half], r.bottom = g.bottom[half];
    r.side_top = g.side_top[half], r.side_bottom = g.side_bottom[half];
    r.min_count = g.min_count[half];
    // Columns [u - half, u + half + 1) clamped to [0, w) at the row's ends.
    const int inner_begin = std::min(end, std::max(u, half));
    const int inner_end = std::max(inner_begin, std::min(end, w - half));
    for (; u < inner_begin; ++u) Window(r, u, 0, std::min(w, u + half + 1));
    for (; u < inner_end; ++u) Window(r, u, u - half, u + half + 1);
    for (; u < end; ++u) Window(r, u, std::max(0, u - half), w);
  }
}

}  // namespace

void EstimateRowNormals(const Frame& frame, const NormalOptions& options, NormalImage* out,
                        NearEdgeFill* fill) {
  const int w = frame.width, h = frame.height;
  thread_local RowScratch scratch;
  scratch.Resize(w, options.max_half_window_px);
  IntegralRows integral(frame, options.max_depth_change_factor, options.max_half_window_px);
  RowWindows g;
  g.width = w;
  g.min_half = options.min_half_window_px, g.max_half = options.max_half_window_px;
  g.radius_px_at_1m = options.support_radius_m * frame.intrinsics.fx_px;
  // (k + 1/2)^2 = sqrt(3) sigma_z fx / (2 z target) with sigma_z = c z^2
  // (NormalOptions::target_noise_rad).
  g.noise_px2_per_m = options.target_noise_rad > 0
                          ? std::sqrt(3.0f) * options.axial_noise_per_m *
                                frame.intrinsics.fx_px / (2.0f * options.target_noise_rad)
                          : 0.0f;
  for (int half = 0; half <= g.max_half; ++half) {
    const double area = static_cast<double>(2 * half + 1) * (2 * half + 1);
    g.min_count[half] = std::max(3.0, options.min_valid_fraction * area);
  }
  thread_local std::vector<double> inv_count;
  const int max_count = (2 * g.max_half + 1) * (2 * g.max_half + 1);
  inv_count.resize(max_count + 1);
  for (int n = 1; n <= max_count; ++n) inv_count[n] = 1.0 / n;
  g.inv_count = inv_count.data();
  for (int v = 0; v < h; ++v) {
    integral.ReleaseBelow(v - g.max_half);
    integral.BuildMasksUpTo(std::min(h - 1, v + g.max_half));
    const std::uint8_t* mask_rows[2 * kMaxHalfWindowPx + 1];
    for (int k = 0; k <= 2 * g.max_half; ++k) {
      const int r = v - g.max_half + k;
      mask_rows[k] = r >= 0 && r < h ? integral.MaskRow(r) : nullptr;
    }
    const std::size_t row = static_cast<std::size_t>(v) * w;
    static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
    const float* xyz = frame.points[row].data();
    std::int32_t* halves = scratch.half.data();
    RowHalfSizes(w, xyz, g.radius_px_at_1m, g.noise_px2_per_m, g.min_half, g.max_half, halves);
    std::uint8_t* dist = scratch.edge_distance.data();
    EdgeDistances(w, g.max_half, mask_rows, dist + w, dist);
    LimitHalvesByEdges(w, g.min_half, dist, halves);
    // Integral rows just in time: up to v + (the row's largest half) + 1.
    // The ring still holds row v - max_half (rows beyond v + max_half + 1
    // are never built), and the windows of larger halves are not read.
    const int row_half = LargestHalf(w, halves);
    integral.BuildUpTo(std::min(h, v + row_half + 1));
    for (int half = 0; half <= row_half; ++half) {
      const int v0 = std::max(0, v - half), v1 = std::min(h - 1, v + half);
      g.top[half] = integral.MomentRow(v0), g.bottom[half] = integral.MomentRow(v1 + 1);
      g.side_top[half] = integral.SideRow(v0), g.side_bottom[half] = integral.SideRow(v1 + 1);
    }
    WindowSums(g, row, &scratch, fill->Waiting());
    RowNormalsFromCovariance(w, scratch.cov.data(), scratch.has_window.data(), xyz,
                             scratch.normal.data(), out->normals[row].data(),
                             out->curvature.data() + row);
    fill->RowDone(v);
  }
}

}  // namespace sg::normals_detail
