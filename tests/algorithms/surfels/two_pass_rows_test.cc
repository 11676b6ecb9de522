// The first pass over a row (two_pass_rows.cc: work pixels from a
// vectorised pass, visited over a bit mask) against the plain run-by-run
// loop that visits every pixel: on random link codes, the same number of
// labels, the same union-find root of every label and of every pixel's
// label (the provisional labels themselves may differ within a set: the
// fast pass lets a pixel join its left neighbour's run when it links only
// to that run's last label above), row after row.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "algorithms/surfels/two_pass_rows.h"

namespace sg::two_pass_detail {
namespace {

// The plain loop: every pixel of every run in turn (the pass before the
// work mask; the same run rule, see two_pass_rows.cc).
void PlainLabelRow(int w, const std::uint8_t* code, const std::uint32_t* above,
                   EquivalenceTable* table, std::uint32_t* lab) {
  std::uint32_t next = table->size();
  int u = 0;
  while (u < w) {
    if (code[u] == 0) {
      lab[u++] = 0;
      continue;
    }
    const int start = u;
    std::uint32_t l = 0, last = 0;
    auto link = [&](std::uint32_t q) {
      if (q == 0 || q == last) return;
      last = q;
      l = l == 0 ? q : table->Union(l, q);
    };
    do {
      const unsigned c = code[u];
      if (c & 2u) link(above[u - 1]);
      if (c & 4u) link(above[u]);
      ++u;
    } while (u < w && (code[u] & 1u));
    if (l == 0) {
      table->parent()[next] = next;
      l = next++;
    }
    std::fill(lab + start, lab + u, l);
  }
  table->size() = next;
}

// Random codes of an h x w image with valid pixels in runs and links that
// respect validity (as RowCodes makes them): long runs under one label
// above and noisy ones.
std::vector<std::uint8_t> RandomCodes(int w, int h, double link_p, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution valid(0.9), link(link_p);
  std::vector<std::uint8_t> ok(static_cast<std::size_t>(w) * h), code(ok.size(), 0);
  for (auto& v : ok) v = valid(rng) ? 1 : 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      if (!ok[i]) continue;
      int c = 8;
      if (u > 0 && ok[i - 1] && link(rng)) c |= 1;
      if (v > 0 && u > 0 && ok[i - w - 1] && link(rng)) c |= 2;
      if (v > 0 && ok[i - w] && link(rng)) c |= 4;
      code[i] = static_cast<std::uint8_t>(c);
    }
  }
  return code;
}

void ExpectSameAsPlain(int w, int h, double link_p, unsigned seed) {
  const std::vector<std::uint8_t> code = RandomCodes(w, h, link_p, seed);
  const std::size_t n = static_cast<std::size_t>(w) * h;
  // Labels with room for the fills' spill past the last row.
  std::vector<std::uint32_t> ours(n + 64, 0), plain(n, 0);
  std::vector<std::uint8_t> scratch(LabelRowScratchBytes(w));
  std::vector<std::uint32_t> plain_parent;
  EquivalenceTable plain_table(n);
  // Run the plain pass over the whole image first (the tables share
  // per-thread storage), then ours, and compare labels and roots.
  for (int v = 0; v < h; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * w;
    PlainLabelRow(w, code.data() + row, plain.data() + (v > 0 ? row - w : row), &plain_table,
                  plain.data() + row);
  }
  const std::uint32_t plain_size = plain_table.size();
  std::vector<std::uint32_t> plain_roots(plain_size);
  for (std::uint32_t x = 0; x < plain_size; ++x) plain_roots[x] = plain_table.Find(x);
  EquivalenceTable table(n);
  for (int v = 0; v < h; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * w;
    const int limit = v + 1 < h ? 2 * w : w;
    LabelRow(w, code.data() + row, ours.data() + (v > 0 ? row - w : row), &table,
             ours.data() + row, limit, scratch.data());
  }
  ASSERT_EQ(table.size(), plain_size);
  for (std::uint32_t x = 1; x < plain_size; ++x) ASSERT_EQ(table.Find(x), plain_roots[x]) << x;
  std::size_t differ = 0, joined = 0;
  for (std::size_t i = 0; i < n; ++i) {
    differ += table.Find(ours[i]) != plain_roots[plain[i]];
    joined += ours[i] != plain[i];
  }
  EXPECT_EQ(differ, 0u);
  if (w >= 64) {
    EXPECT_GT(joined, 0u);  // the joining rule was exercised
  }
}

TEST(TwoPassRowsTest, EqualsThePlainLoopOnRandomCodes) {
  ExpectSameAsPlain(640, 24, 0.95, 1);  // long runs, mostly one label above
  ExpectSameAsPlain(640, 24, 0.6, 2);   // short, noisy runs
  ExpectSameAsPlain(97, 31, 0.8, 3);    // a width that is not a multiple of 64
  ExpectSameAsPlain(5, 7, 0.7, 4);      // narrower than a mask word
}

}  // namespace
}  // namespace sg::two_pass_detail
