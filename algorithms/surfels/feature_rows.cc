#include "algorithms/surfels/feature_rows.h"

#include <algorithm>
#include <cstring>

#include "algorithms/core/simd_clones.h"

namespace sg {
namespace {

// Whether any of valid[u .. u + kValidBlockPx - 1] (clipped to w) is set.
bool AnyValid(const std::uint8_t* valid, int u, int w) {
  if (u + kValidBlockPx > w) {
    return std::any_of(valid + u, valid + w,
                       [](std::uint8_t x) { return x != 0; });
  }
  static_assert(kValidBlockPx == 16);
  std::uint64_t lo, hi;
  std::memcpy(&lo, valid + u, 8);
  std::memcpy(&hi, valid + u + 8, 8);
  return (lo | hi) != 0;
}

// count[u] = column[u - radius] + ... + column[u + radius] - centre[u]
// (column is zero-padded): one vectorised pass per shift, instead of a
// running prefix sum, whose serial float additions were a latency chain.
SG_SIMD_CLONES void BoxRow(int w, int radius, const float* __restrict column,
                           const float* __restrict centre,
                           float* __restrict count) {
  for (int u = 0; u < w; ++u) count[u] = -centre[u];
  for (int k = -radius; k <= radius; ++k) {
    for (int u = 0; u < w; ++u) count[u] += column[u + k];
  }
}

}  // namespace

void ValidRanges(int w, const std::uint8_t* valid,
                 std::vector<PixelRange>* ranges) {
  ranges->clear();
  bool open = false;
  for (int u = 0; u < w; u += kValidBlockPx) {
    const bool any = AnyValid(valid, u, w);
    if (any && open) {
      ranges->back().end = std::min(w, u + kValidBlockPx);
    } else if (any) {
      ranges->push_back({u, std::min(w, u + kValidBlockPx)});
    }
    open = any;
  }
}

NeighbourCounts::NeighbourCounts(int w, int radius) : radius_(radius) {
  thread_local std::vector<float> buffer;
  // Column sums with `radius` zeros on either side (the image border), then
  // the counts.
  buffer.assign(2 * static_cast<std::size_t>(w) + 2 * radius, 0.0f);
  column_ = buffer.data() + radius, count_ = column_ + w + radius;
}

void NeighbourCounts::Add(const float* row,
                          const std::vector<PixelRange>& ranges) {
  for (const PixelRange& r : ranges) {
    for (int u = r.begin; u < r.end; ++u) column_[u] += row[u];
  }
}

const float* NeighbourCounts::Next(const float* centre,
                                   const std::vector<PixelRange>& ranges,
                                   const float* add,
                                   const std::vector<PixelRange>& add_ranges,
                                   const float* drop,
                                   const std::vector<PixelRange>& drop_ranges) {
  // column[u] = valid pixels of column u in rows [v - radius, v + radius].
  if (add != nullptr) Add(add, add_ranges);
  if (drop != nullptr) {
    for (const PixelRange& r : drop_ranges) {
      for (int u = r.begin; u < r.end; ++u) column_[u] -= drop[u];
    }
  }
  for (const PixelRange& r : ranges) {
    BoxRow(r.end - r.begin, radius_, column_ + r.begin, centre + r.begin,
           count_ + r.begin);
  }
  return count_;
}

}  // namespace sg
