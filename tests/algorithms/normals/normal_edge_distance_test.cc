// The vectorised edge distances and half-size limit (normal_edge_distance.cc)
// against a plain search: for each pixel, the largest half-size whose window
// (clipped to the image) holds no edge pixel, found by shrinking the window
// one step at a time, as the definition in organized_normals.h reads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "algorithms/normals/normal_rows.h"

namespace sg::normals_detail {
namespace {

// The plain search: start at `half` and shrink while the window around
// (u, v) holds an edge pixel; -1 below min_half, 0 for half 0 (invalid).
int PlainHalf(const std::vector<std::uint8_t>& mask, int w, int h, int u, int v, int half,
              int min_half) {
  if (half == 0) return 0;
  for (; half >= min_half; --half) {
    bool clean = true;
    for (int y = std::max(0, v - half); y <= std::min(h - 1, v + half); ++y) {
      for (int x = std::max(0, u - half); x <= std::min(w - 1, u + half); ++x) {
        clean = clean && mask[static_cast<std::size_t>(y) * w + x] == 0;
      }
    }
    if (clean) return half;
  }
  return -1;
}

void ExpectPlainHalves(int w, int h, int min_half, int max_half, double edge_fraction,
                       unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution edge(edge_fraction);
  std::uniform_int_distribution<int> size(0, max_half);
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(w) * h);
  for (auto& m : mask) m = edge(rng) ? 1 : 0;
  std::vector<std::uint8_t> column(w + 2 * max_half), dist(w);
  std::vector<std::int32_t> half(w);
  int differ = 0;
  for (int v = 0; v < h; ++v) {
    std::vector<const std::uint8_t*> rows(2 * max_half + 1, nullptr);
    for (int k = 0; k <= 2 * max_half; ++k) {
      const int r = v - max_half + k;
      if (r >= 0 && r < h) rows[k] = mask.data() + static_cast<std::size_t>(r) * w;
    }
    EdgeDistances(w, max_half, rows.data(), column.data(), dist.data());
    std::vector<std::int32_t> start(w);
    for (int u = 0; u < w; ++u) {
      const int s = size(rng);  // 0: invalid point, else in [min_half, max_half]
      start[u] = half[u] = s == 0 ? 0 : std::max(s, min_half);
    }
    LimitHalvesByEdges(w, min_half, dist.data(), half.data());
    for (int u = 0; u < w; ++u) {
      differ += half[u] != PlainHalf(mask, w, h, u, v, start[u], min_half);
    }
  }
  EXPECT_EQ(differ, 0) << w << "x" << h << " halves " << min_half << ".." << max_half;
}

TEST(NormalEdgeDistanceTest, EqualsThePlainSearch) {
  ExpectPlainHalves(67, 23, 1, 6, 0.01, 1);   // sparse edges, the default sizes
  ExpectPlainHalves(67, 23, 1, 6, 0.08, 2);   // dense edges
  ExpectPlainHalves(131, 31, 2, 9, 0.02, 3);  // another ring, min half 2
  ExpectPlainHalves(9, 5, 1, 6, 0.05, 4);     // windows wider than the image
  ExpectPlainHalves(40, 12, 1, 6, 0.0, 5);    // no edge at all
}

}  // namespace
}  // namespace sg::normals_detail
