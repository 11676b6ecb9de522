#include "algorithms/surfels/feature_rows.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

namespace sg {
namespace {

// Rows of random validity, mostly long runs with single pixels between:
// ranges are whole blocks (the last one clipped), in order, at least one
// block apart, and a block is in a range exactly when it holds a valid pixel.
TEST(FeatureRowsTest, ValidRangesAreTheBlocksWithAValidPixel) {
  std::mt19937 rng(3);
  for (int w : {1, 15, 16, 17, 100, 640}) {
    for (int trial = 0; trial < 50; ++trial) {
      std::vector<std::uint8_t> valid(w);
      const int density = trial % 5;  // 0: none valid .. 4: all valid
      for (auto& x : valid) x = static_cast<int>(rng() % 4) < density ? 1 : 0;
      std::vector<PixelRange> ranges;
      ValidRanges(w, valid.data(), &ranges);
      std::vector<bool> covered(w, false);
      int last_end = -kValidBlockPx;
      for (const PixelRange& r : ranges) {
        ASSERT_EQ(r.begin % kValidBlockPx, 0);
        ASSERT_TRUE(r.end == w || r.end % kValidBlockPx == 0);
        ASSERT_LT(r.begin, r.end);
        ASSERT_GE(r.begin - last_end, kValidBlockPx);
        last_end = r.end;
        for (int u = r.begin; u < r.end; ++u) covered[u] = true;
      }
      for (int b = 0; b < w; b += kValidBlockPx) {
        bool any = false;
        for (int u = b; u < std::min(w, b + kValidBlockPx); ++u)
          any = any || valid[u];
        ASSERT_EQ(any, static_cast<bool>(covered[b]))
            << "w " << w << " block " << b;
      }
    }
  }
}

// The counts of every row's valid pixels against a plain count of the valid
// pixels in the window (centre excluded, clipped at the image border).
TEST(FeatureRowsTest, NeighbourCountsAsAPlainWindowCount) {
  const int w = 70, h = 9;
  for (int radius : {1, 2, 3}) {
    std::mt19937 rng(radius);
    std::vector<std::uint8_t> valid(w * h);
    for (int i = 0; i < w * h; ++i)
      valid[i] = (i / 23) % 3 != 0 && rng() % 5 != 0;
    std::vector<float> weight(valid.begin(), valid.end());
    std::vector<std::vector<PixelRange>> ranges(h);
    for (int v = 0; v < h; ++v)
      ValidRanges(w, valid.data() + v * w, &ranges[v]);
    NeighbourCounts counts(w, radius);
    for (int v = 0; v < radius; ++v)
      counts.Add(weight.data() + v * w, ranges[v]);
    for (int v = 0; v < h; ++v) {
      const bool add = v + radius < h, drop = v - radius - 1 >= 0;
      const float* count =
          counts.Next(weight.data() + v * w, ranges[v],
                      add ? weight.data() + (v + radius) * w : nullptr,
                      ranges[add ? v + radius : 0],
                      drop ? weight.data() + (v - radius - 1) * w : nullptr,
                      ranges[drop ? v - radius - 1 : 0]);
      for (int u = 0; u < w; ++u) {
        if (!valid[v * w + u]) continue;
        int expected = -1;  // the centre
        for (int vv = std::max(0, v - radius);
             vv <= std::min(h - 1, v + radius); ++vv) {
          for (int uu = std::max(0, u - radius);
               uu <= std::min(w - 1, u + radius); ++uu) {
            expected += valid[vv * w + uu];
          }
        }
        ASSERT_EQ(count[u], static_cast<float>(expected))
            << radius << " " << v << " " << u;
      }
    }
  }
}

}  // namespace
}  // namespace sg
