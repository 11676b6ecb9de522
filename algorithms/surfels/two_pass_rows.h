// Internal to algorithms/surfels: the union-find table and the first pass
// of TwoPassLabeling over one pixel row (two_pass_labeling.h has the
// method; two_pass_rows.cc the row pass).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sg::two_pass_detail {

// Union-find over provisional labels; the root of a set is its smallest
// label, so the result does not depend on the order of the unions, and
// every label's parent is not larger than the label (Finish relies on it). Sized
// for the worst case (one label per pixel) up front, so a new label is a
// store and a counter increment, without a branch (see LabelRow).
class EquivalenceTable {
 public:
  explicit EquivalenceTable(std::size_t max_labels) {
    // Per-thread and reused across frames (no allocation per call).
    thread_local std::vector<std::uint32_t> buffer;
    if (buffer.size() < max_labels + 2) buffer.resize(max_labels + 2);
    parent_ = buffer.data();
    parent_[0] = 0;  // label 0 = background
  }
  std::uint32_t* parent() { return parent_; }
  std::uint32_t& size() { return size_; }  // labels 0..size-1 exist
  std::uint32_t Find(std::uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];  // path halving
      x = parent_[x];
    }
    return x;
  }
  // Joins the sets of a and b; returns the root of the joined set.
  std::uint32_t Union(std::uint32_t a, std::uint32_t b) {
    a = Find(a), b = Find(b);
    if (a < b) return parent_[b] = a;
    parent_[a] = b;
    return b;
  }

 private:
  std::uint32_t* parent_;
  std::uint32_t size_ = 1;
};

// Scratch bytes LabelRow needs for a row of w pixels.
inline std::size_t LabelRowScratchBytes(int w) {
  return (static_cast<std::size_t>(w) + 63) / 64 * 64;
}

// First pass over one row of w pixels: provisional labels and their
// equivalences, run by run (see two_pass_rows.cc). `code` has one byte per
// pixel: bit 3 = valid, bits 0, 1, 2 = linked with the valid left,
// left-top, top neighbour (0 for an invalid pixel). `above` is the label
// row above (read only where the codes link to it, and compared with its
// left neighbour). lab[0 .. limit - 1] may be written (limit >= w); only
// lab[0 .. w - 1] is final. `scratch` holds LabelRowScratchBytes(w) bytes.
void LabelRow(int w, const std::uint8_t* code, const std::uint32_t* above,
              EquivalenceTable* table, std::uint32_t* lab, int limit, std::uint8_t* scratch);

}  // namespace sg::two_pass_detail
