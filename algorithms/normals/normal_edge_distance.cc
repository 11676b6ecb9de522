// The depth discontinuities of EstimateOrganizedNormals (normal_rows.h): the
// edge mask of each pixel row and, per output row, the chessboard distance
// of every pixel to the nearest depth-discontinuity pixel, as a separable
// min filter over the rows of the edge mask. Float and byte arithmetic over
// contiguous rows, so each pass vectorises (64 pixels per instruction in
// the AVX-512 clone's byte passes).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "algorithms/core/simd_clones.h"
#include "algorithms/normals/normal_rows.h"

namespace sg::normals_detail {
namespace {

// 1 where the 4-neighbour pair (i, j) of depths zi, zj is a depth
// discontinuity; false when either depth is NaN (the comparison fails).
inline std::uint8_t Jump(float zi, float zj, float factor) {
  return std::fabs(zi - zj) > factor * std::min(zi, zj);
}

// The edge mask of a pixel row of depths z: edge[u] = 1 when any of the
// pixel's four pairs jumps, from its right and left jumps (each evaluated
// as the pair (u, u + 1) is, so the bits are those of one right-jump row),
// its down jump (to `below`, the next row's depths, when given; written to
// down[u] for the next row) and `up` (the row above's down jumps). One
// branch-free pass over contiguous arrays (session 8: the right and down
// jumps were two passes over the strided depths and the mask a third,
// unvectorised one).
SG_SIMD_CLONES void MaskFromDepths(int w, const float* __restrict z, const float* __restrict below,
                                   float factor, const std::uint8_t* __restrict up,
                                   std::uint8_t* __restrict down,
                                   std::uint8_t* __restrict edge) {
  if (below == nullptr) {
    for (int u = 0; u < w; ++u) down[u] = 0;
  } else {
    for (int u = 0; u < w; ++u) down[u] = Jump(z[u], below[u], factor);
  }
  if (w == 1) {
    edge[0] = down[0] | up[0];
    return;
  }
  edge[0] = Jump(z[0], z[1], factor) | down[0] | up[0];
  for (int u = 1; u + 1 < w; ++u) {
    edge[u] = Jump(z[u], z[u + 1], factor) | Jump(z[u - 1], z[u], factor) | down[u] | up[u];
  }
  edge[w - 1] = Jump(z[w - 2], z[w - 1], factor) | down[w - 1] | up[w - 1];
}

// column[u] = min(column[u], dist) where mask[u] is 1 (mask is 0 / 1).
SG_SIMD_CLONES void MinWhereMasked(int w, std::uint8_t dist, const std::uint8_t* __restrict mask,
                                   std::uint8_t* __restrict column) {
  for (int u = 0; u < w; ++u) {
    const std::uint8_t candidate = mask[u] != 0 ? dist : column[u];
    column[u] = std::min(column[u], candidate);
  }
}

// dist[u] = min over |du| <= max_half of max(|du|, column[u + du]); column
// has max_half entries of `far` on either side (no edge outside the image).
SG_SIMD_CLONES void MinOverColumns(int w, int max_half, const std::uint8_t* __restrict column,
                                   std::uint8_t* __restrict dist) {
  for (int u = 0; u < w; ++u) dist[u] = column[u];
  for (int k = 1; k <= max_half; ++k) {
    const std::uint8_t du = static_cast<std::uint8_t>(k);
    for (int u = 0; u < w; ++u) {
      const std::uint8_t nearer = std::min(column[u - k], column[u + k]);
      dist[u] = std::min(dist[u], std::max(du, nearer));
    }
  }
}

// half[u] = min(half[u], dist[u] - 1) where half[u] > 0 (a valid point), -1
// when that is below min_half (no clean window).
SG_SIMD_CLONES void LimitHalves(int w, int min_half, const std::uint8_t* __restrict dist,
                                std::int32_t* __restrict half) {
  for (int u = 0; u < w; ++u) {
    const std::int32_t limited = std::min(half[u], std::int32_t{dist[u]} - 1);
    const std::int32_t h = limited < min_half ? -1 : limited;
    half[u] = half[u] > 0 ? h : 0;
  }
}

}  // namespace

void EdgeDistances(int w, int max_half, const std::uint8_t* const* mask_rows,
                   std::uint8_t* column, std::uint8_t* dist) {
  const std::uint8_t far = static_cast<std::uint8_t>(max_half + 1);
  std::fill(column, column + w + 2 * max_half, far);
  std::uint8_t* inner = column + max_half;
  for (int k = 0; k <= 2 * max_half; ++k) {
    if (mask_rows[k] == nullptr) continue;
    const int dv = k < max_half ? max_half - k : k - max_half;
    MinWhereMasked(w, static_cast<std::uint8_t>(dv), mask_rows[k], inner);
  }
  MinOverColumns(w, max_half, inner, dist);
}

void EdgeMaskOfRow(int w, const float* z, const float* below, float factor,
                   const std::uint8_t* up, std::uint8_t* down, std::uint8_t* edge) {
  MaskFromDepths(w, z, below, factor, up, down, edge);
}

void LimitHalvesByEdges(int w, int min_half, const std::uint8_t* dist, std::int32_t* half) {
  LimitHalves(w, min_half, dist, half);
}

}  // namespace sg::normals_detail
