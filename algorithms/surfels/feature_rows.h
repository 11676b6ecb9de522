// Row helpers of the features stage (point_features.cc), internal to it:
// the valid ranges of a row, over which the per-pixel kernels run, and
// Eq. 3's neighbour counts.
#pragma once

#include <cstdint>
#include <vector>

namespace sg {

// Pixel range [begin, end) of a row.
struct PixelRange {
  int begin, end;
};

// Ranges of whole kValidBlockPx-pixel blocks (the last one clipped to w) that
// hold every valid pixel of a row: the runs of blocks with a valid pixel.
// The frames have 12-44 % invalid pixels (no depth), in a few long runs per
// row, and every output of an invalid pixel is a constant (NaN, or a zero
// angle), so the per-pixel kernels run over these ranges only. Whole
// blocks, so that the kernels' vector loops (8 or 16 lanes) have no
// remainder iterations but at the row end; ranges are at least one block
// apart. valid[u] is 0 or 1.
constexpr int kValidBlockPx = 16;
void ValidRanges(int w, const std::uint8_t* valid,
                 std::vector<PixelRange>* ranges);

// Runs kernel(range) on each of a row's ranges and gap(begin, end) on the
// pixels between and around them ([0, w) is covered once, in order): the
// per-pixel kernels over the valid pixels, their constant elsewhere.
template <class Kernel, class Gap>
void ForRangesAndGaps(int w, const std::vector<PixelRange>& ranges, Kernel kernel,
                      Gap gap) {
  int done = 0;
  for (const PixelRange& r : ranges) {
    gap(done, r.begin);
    kernel(r);
    done = r.end;
  }
  gap(done, w);
}

// Number of valid normals in the (2 radius + 1)^2 window of every pixel,
// centre excluded (the denominator of Eq. 3): a separable box sum of the
// 0/1 weights, instead of a count per pixel pair. Row by row: Next() gives
// the counts of rows 0, 1, ... in turn, from the weight rows it is handed
// (the features stage keeps only a ring of rows). The values are small
// integers, so every float sum is exact and the order of the additions does
// not matter. Over valid ranges only: the weights outside are 0, and only
// the valid pixels' counts are used. Per-thread buffers, reused across
// frames (one instance per thread at a time).
class NeighbourCounts {
 public:
  NeighbourCounts(int w, int radius);
  // Adds a weight row to the column sums (rows 0 .. radius - 1 before the
  // first Next()), over its valid ranges.
  void Add(const float* row, const std::vector<PixelRange>& ranges);
  // Counts of the next row v (at its valid ranges; elsewhere undefined)
  // from its own weights, those of row v + radius (`add`, nullptr past the
  // last row) and of row v - radius - 1 (`drop`, nullptr before the first),
  // each with its valid ranges; valid until the next call.
  const float* Next(const float* centre, const std::vector<PixelRange>& ranges,
                    const float* add, const std::vector<PixelRange>& add_ranges,
                    const float* drop,
                    const std::vector<PixelRange>& drop_ranges);

 private:
  int radius_;
  float *column_, *count_;
};

}  // namespace sg
