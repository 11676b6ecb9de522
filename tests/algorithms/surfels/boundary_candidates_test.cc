#include "algorithms/surfels/boundary_candidates.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace sg {
namespace {

using ::testing::ElementsAre;

// A 7 x 7 frame at z = 1 m (fx = 525: 1.905 mm per pixel), every pixel a
// fronto-parallel grid point, all unlabeled; the centre pixel (3, 3) is
// p = (0, 0, 1). With the defaults (sigma 5, delta_adj 5 mm, step
// 2.85e-3 m at 1 m) t = max(5 mm, d_px * 1.905 mm + 2.85 mm).
struct Grid {
  Frame frame = Frame::Allocate("grid", 7, 7);
  LabelImage labels{7, 7};
  SurfelOptions options;
  Grid() {
    for (int v = 0; v < 7; ++v) {
      for (int u = 0; u < 7; ++u) {
        frame.points[labels.Index(u, v)] = frame.intrinsics.BackProject(
            frame.intrinsics.cx_px + (u - 3), frame.intrinsics.cy_px + (v - 3), 1.0f);
      }
    }
    frame.points[labels.Index(3, 3)] = {0, 0, 1};
    labels.at(3, 3) = 1;
  }
  void Put(int u, int v, Label l, Eigen::Vector3f p) {
    labels.at(u, v) = l;
    frame.points[labels.Index(u, v)] = p;
  }
  std::vector<Label> Find(int u, int v, const std::uint8_t* excluded = nullptr) const {
    const BoundaryCandidates search(frame, options);
    Label out[BoundaryCandidates::kMaxCandidates];
    const int n = search.Find(labels, u, v, labels.at(u, v), excluded, out);
    return std::vector<Label>(out, out + n);
  }
};

TEST(BoundaryCandidatesTest, AloneInItsPatchOnlyTheOwnSurfel) {
  const Grid g;
  EXPECT_THAT(g.Find(3, 3), ElementsAre(1));
}

// Direct neighbours: t = max(5 mm, 4.76 mm) = delta_adj.
TEST(BoundaryCandidatesTest, ANeighbourCountsWhenCloserThanDeltaAdj) {
  Grid g;
  g.Put(4, 3, 2, {0.0049f, 0, 1});
  g.Put(2, 3, 3, {-0.0051f, 0, 1});
  EXPECT_THAT(g.Find(3, 3), ElementsAre(1, 2));
}

// The diagonal corner (2 * sqrt 2 px): t = 2.83 * 1.905 + 2.85 = 8.24 mm.
TEST(BoundaryCandidatesTest, TheThresholdGrowsWithThePixelDistance) {
  Grid g;
  g.Put(5, 5, 2, {0, 0, 1.0080f});
  g.Put(1, 1, 3, {0, 0, 1.0085f});
  EXPECT_THAT(g.Find(3, 3), ElementsAre(1, 2));
  // Outside the 5 x 5 patch nothing counts, however close.
  Grid h;
  h.Put(6, 3, 4, {0.001f, 0, 1});
  EXPECT_THAT(h.Find(3, 3), ElementsAre(1));
}

TEST(BoundaryCandidatesTest, RasterOrderDuplicatesOnceAndExclusions) {
  Grid g;
  const Eigen::Vector3f near{0.001f, 0, 1};
  g.Put(4, 4, 2, near);
  g.Put(3, 2, 3, near);
  g.Put(2, 4, 2, near);
  g.Put(4, 2, 5, near);
  g.Put(2, 2, 1, near);  // the own surfel again
  EXPECT_THAT(g.Find(3, 3), ElementsAre(1, 3, 5, 2));
  std::uint8_t excluded[6] = {0, 0, 0, 1, 0, 0};
  EXPECT_THAT(g.Find(3, 3, excluded), ElementsAre(1, 5, 2));
}

TEST(BoundaryCandidatesTest, AtMostKMaxCandidatesInRasterOrder) {
  Grid g;
  Label next = 2;
  for (int v = 1; v <= 5; ++v)
    for (int u = 1; u <= 5; ++u)
      if (u != 3 || v != 3) g.Put(u, v, next++, {0.001f, 0, 1});
  const std::vector<Label> found = g.Find(3, 3);
  ASSERT_EQ(found.size(), static_cast<std::size_t>(BoundaryCandidates::kMaxCandidates));
  for (int c = 0; c < BoundaryCandidates::kMaxCandidates; ++c) EXPECT_EQ(found[c], c + 1);
}

TEST(BoundaryCandidatesTest, ThePatchIsClippedAtTheImageBorder) {
  Grid g;
  g.Put(0, 0, 7, g.frame.points[0]);
  g.Put(1, 0, 8, g.frame.points[1]);
  EXPECT_THAT(g.Find(0, 0), ElementsAre(7, 8));
}

TEST(BoundaryCandidatesTest, IsBoundaryPixelNeedsAFourNeighbourInAnotherSurfel) {
  Grid g;
  EXPECT_FALSE(IsBoundaryPixel(g.labels, 3, 3, 1));  // unlabeled neighbours only
  g.labels.at(4, 4) = 2;                             // diagonal: not a 4-neighbour
  EXPECT_FALSE(IsBoundaryPixel(g.labels, 3, 3, 1));
  g.labels.at(3, 4) = 2;
  EXPECT_TRUE(IsBoundaryPixel(g.labels, 3, 3, 1));
  g.labels.at(0, 0) = 2;
  g.labels.at(1, 0) = 2;
  EXPECT_FALSE(IsBoundaryPixel(g.labels, 0, 0, 2));
  g.labels.at(0, 1) = 3;
  EXPECT_TRUE(IsBoundaryPixel(g.labels, 0, 0, 2));
}

}  // namespace
}  // namespace sg
