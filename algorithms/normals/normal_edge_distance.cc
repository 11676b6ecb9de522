// The window-size limit of EstimateOrganizedNormals (normal_rows.h): per
// output row, the chessboard distance of every pixel to the nearest
// depth-discontinuity pixel, as a separable min filter over the rows of the
// edge mask. Byte arithmetic over contiguous rows, so each pass vectorises
// (64 pixels per instruction in the AVX-512 clone).
#include <algorithm>
#include <cstdint>

#include "algorithms/core/simd_clones.h"
#include "algorithms/normals/normal_rows.h"

namespace sg::normals_detail {
namespace {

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

void LimitHalvesByEdges(int w, int min_half, const std::uint8_t* dist, std::int32_t* half) {
  LimitHalves(w, min_half, dist, half);
}

}  // namespace sg::normals_detail
