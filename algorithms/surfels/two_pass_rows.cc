// The first pass of TwoPassLabeling over one row (two_pass_rows.h).
//
// A run is a maximal sequence of valid pixels joined by left links (or
// known to be in their left neighbour's set, see WorkFlag); all its
// pixels are in one set, so they share one label: the first label of the
// row above that a pixel of the run links to (top or left-top), or a new
// label when the run links to none. Every other linked label above is
// united with it, skipping a label equal to the last one seen (the row
// above is labelled run by run too, so consecutive links mostly repeat a
// label). The sets are those of the pixel-by-pixel Shapiro & Stockman pass;
// only the provisional labels inside a set differ, and the second pass
// numbers sets, not labels. New labels are created in raster order of the
// runs, and the first run of a set links to nothing above (an earlier pixel
// of the set would be above it), so a set's smallest label is that of its
// first pixel (see TwoPassLabeling).
//
// Most pixels of a run repeat the link of their left neighbour (a top link
// to the same label above). Such a pixel cannot change anything, so a
// vectorised pass marks only the pixels that can (the "work" pixels: run
// starts and links that may be new), and the scalar pass visits those by
// scanning a bit mask. Visiting pixel by pixel, the end of every run was a
// data-dependent branch (mispredicted once per run; the real frames have
// many short runs); over the mask, a run is closed when the next one starts.
#include "algorithms/surfels/two_pass_rows.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include "algorithms/core/simd_clones.h"

namespace sg::two_pass_detail {
namespace {

// work[u] = 1 where pixel u is valid and not "seen". A seen pixel cannot
// change the state, so it is not visited: one that continues a run (left
// link) and links to nothing above, or one that links above only to the
// last label seen, which is known from its left neighbour alone when that
// one has a link above: after a pixel with a top link the last label is its
// top label (above[u - 1]), after one with only a left-top link its
// left-top label (above[u - 2]); by induction this holds after seen pixels
// too. The latter is seen even without a left link: it is in the set of
// that label, as the open run is, so it joins the open run (its label and
// fill; the sets are unchanged, and it creates no label, as it links
// above). This skips about a tenth of the run starts of the real frames
// (adjacent runs split by the left comparison that link to one label
// above). Every other valid pixel is a work pixel.
// The work flag of pixel u >= 1 from its code, its left neighbour's code
// and the labels above at u, u - 1 and u - 2 (`above2`; any value at u = 1,
// where the left neighbour has no left-top link, so it is not used).
inline std::uint8_t WorkFlag(std::uint32_t c, std::uint32_t previous, std::uint32_t above0,
                             std::uint32_t above1, std::uint32_t above2) {
  const std::uint32_t last = (previous & 4u) != 0 ? above1 : above2;
  const std::uint32_t known = (previous >> 1) | (previous >> 2);
  const std::uint32_t diag_same = (~c >> 1) | (above1 == last ? 1u : 0u);
  const std::uint32_t top_same = (~c >> 2) | (above0 == last ? 1u : 0u);
  const std::uint32_t no_link = (c & 6u) == 0 ? 1u : 0u;
  const std::uint32_t seen = ((c & no_link) | (known & diag_same & top_same & ~no_link)) & 1u;
  return static_cast<std::uint8_t>((c != 0 ? 1u : 0u) & ~seen);
}

SG_SIMD_CLONES void RowWork(int w, const std::uint8_t* __restrict code,
                            const std::uint32_t* __restrict above,
                            std::uint8_t* __restrict work) {
  work[0] = code[0] != 0;
  if (w > 1) work[1] = WorkFlag(code[1], code[0], above[1], above[0], above[0]);
  for (int u = 2; u < w; ++u) {
    work[u] = WorkFlag(code[u], code[u - 1], above[u], above[u - 1], above[u - 2]);
  }
}

// lab[u] = 0 at invalid pixels (the run fills span the gaps between runs).
SG_SIMD_CLONES void ZeroInvalid(int w, const std::uint8_t* __restrict code,
                                std::uint32_t* __restrict lab) {
  for (int u = 0; u < w; ++u) lab[u] = code[u] != 0 ? lab[u] : 0u;
}

// Bit k = byte k (0 / 1) of 8 bytes: the products of the bytes with the
// multiplier's powers of two land on distinct bits, without carries.
inline std::uint64_t PackBits8(const std::uint8_t* bytes) {
  std::uint64_t x;
  std::memcpy(&x, bytes, sizeof(x));
  return (x * 0x0102040810204080ull) >> 56;
}

// lab[start, end) = l, in blocks of 32 labels (a few vector stores),
// the first block unconditionally: runs on the real frames are mostly a few
// pixels long, so the loop is rarely entered and its length-dependent
// branch rarely mispredicted. The last block may spill past `end` onto
// pixels the first pass writes later (the rest of this row, the next row),
// never past lab[limit - 1]; near the limit an exact fill.
inline void FillRun(std::uint32_t* lab, int start, int end, int limit, std::uint32_t l) {
  constexpr int kBlock = 32;  // 16 before: 4 % slower on the real frames
  if (end + kBlock - 1 < limit) {
    for (int k = 0; k < kBlock; ++k) lab[start + k] = l;
    for (int u = start + kBlock; u < end; u += kBlock) {
      for (int k = 0; k < kBlock; ++k) lab[u + k] = l;
    }
  } else {
    std::fill(lab + start, lab + end, l);
  }
}

}  // namespace

void LabelRow(int w, const std::uint8_t* code, const std::uint32_t* above,
              EquivalenceTable* table, std::uint32_t* lab, int limit, std::uint8_t* scratch) {
  std::uint8_t* work = scratch;
  RowWork(w, code, above, work);
  const int padded = static_cast<int>(LabelRowScratchBytes(w));
  std::fill(work + w, work + padded, 0);
  std::uint32_t* parent = table->parent();
  std::uint32_t next = table->size();
  int start = -1;  // first pixel of the open run
  std::uint32_t l = 0, last = 0;
  auto link = [&](std::uint32_t q) {
    if (q == last) return;
    last = q;
    l = l == 0 ? q : table->Union(l, q);
  };
  // The open run takes its label (a new one when it linked to none) and
  // fills up to `end` (its pixels and the invalid ones after it). Branch-
  // free: whether a run links above is data-dependent; writing
  // parent[next] when no label is created is harmless (label `next` does
  // not exist yet, and the table has room for it).
  auto close = [&](int end) {
    const std::uint32_t fresh = l == 0 ? 1u : 0u;
    parent[next] = next;
    l += next & (0u - fresh);  // l = fresh ? next : l, as a mask
    next += fresh;
    FillRun(lab, start, end, limit, l);
  };
  for (int base = 0; base < padded; base += 64) {
    std::uint64_t bits = 0;
    for (int k = 0; k < 64; k += 8) bits |= PackBits8(work + base + k) << k;
    for (; bits != 0; bits &= bits - 1) {
      const int u = base + std::countr_zero(bits);
      const unsigned c = code[u];
      // The linked labels, loaded unconditionally and masked (0 = no link;
      // the left-top index is clamped at u = 0, where there is no link).
      const std::uint32_t d = above[u > 0 ? u - 1 : 0] & (0u - ((c >> 1) & 1u));
      const std::uint32_t t = above[u] & (0u - ((c >> 2) & 1u));
      if ((c & 1u) == 0) {  // a run starts (no left link)
        if (start >= 0) close(u);
        // link(d) then link(t) from l = last = 0, as selects: l = the first
        // linked label, last = the last; a union only for two different.
        start = u;
        l = d + (t & (0u - (d == 0 ? 1u : 0u)));     // d != 0 ? d : t, as masks
        last = t + (d & (0u - (t == 0 ? 1u : 0u)));  // t != 0 ? t : d
        if ((d != 0) & (t != 0) & (d != t)) l = table->Union(d, t);
      } else if (((d != 0) & (d != last)) | ((t != 0) & (t != last))) {
        if (d != 0) link(d);
        if (t != 0) link(t);
      }
    }
  }
  if (start >= 0) close(w);
  table->size() = next;
  ZeroInvalid(w, code, lab);
}

}  // namespace sg::two_pass_detail
