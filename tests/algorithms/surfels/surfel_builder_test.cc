#include "algorithms/surfels/surfel_builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace sg {
namespace {

// Labels 0..3 in 3 x 2 pixel blocks, about one pixel in eight changed to
// another label: segments with holes, unlabeled pixels, one-pixel pieces
// and the frame border.
LabelImage BlockLabels(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> label(0, 3), noise(0, 7);
  LabelImage labels(w, h);
  std::vector<Label> blocks(static_cast<std::size_t>((w + 2) / 3) *
                            ((h + 1) / 2));
  for (Label& b : blocks) b = static_cast<Label>(label(rng));
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      Label l = blocks[static_cast<std::size_t>(v / 2) * ((w + 2) / 3) + u / 3];
      if (noise(rng) == 0) l = static_cast<Label>(label(rng));
      labels.at(u, v) = l;
    }
  }
  return labels;
}

// The definition written out: some 4-neighbour is outside the image or
// has another label.
bool ReferenceBoundary(const LabelImage& labels, int u, int v) {
  const Label l = labels.at(u, v);
  for (auto [du, dv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
    const int x = u + du, y = v + dv;
    if (x < 0 || y < 0 || x >= labels.width() || y >= labels.height() ||
        labels.at(x, y) != l)
      return true;
  }
  return false;
}

// Every Surfel::boundary that BuildSurfels makes holds exactly the
// surfel's pixels for which IsSurfelBoundaryPixel holds (the definition
// MergeObjectSurfels and ComputeSurfelStats use), in raster order; also on
// frames one and two pixels wide or high.
TEST(SurfelBuilderTest, BoundaryIsIsSurfelBoundaryPixel) {
  const std::pair<int, int> sizes[] = {{23, 17}, {40, 3}, {2, 5},
                                       {1, 4},   {5, 2},  {6, 1}};
  unsigned seed = 1;
  for (auto [w, h] : sizes) {
    const LabelImage labels = BlockLabels(w, h, seed++);
    Frame frame = Frame::Allocate("blocks", w, h);
    for (std::size_t i = 0; i < frame.size(); ++i)
      frame.points[i] = {0.0f, 0.0f, 1.0f};
    NormalImage normals;
    normals.width = w, normals.height = h;
    normals.normals.assign(frame.size(), Eigen::Vector3f(0.0f, 0.0f, -1.0f));
    PointFeatures features;
    features.width = w, features.height = h;
    features.valid.assign(frame.size(), 1);
    features.beta_rad.assign(frame.size(), 0.0f);
    features.gamma_rad.assign(frame.size(), 0.0f);
    features.lab.assign(frame.size(), Eigen::Vector3f::Zero());
    std::vector<Surfel> surfels;
    BuildSurfels(frame, normals, features, labels, &surfels);
    ASSERT_FALSE(surfels.empty());
    std::size_t labelled = 0;
    for (const Surfel& s : surfels) {
      std::vector<std::uint32_t> expected;
      for (std::uint32_t i : s.pixels) {
        const int u = static_cast<int>(i) % w, v = static_cast<int>(i) / w;
        EXPECT_EQ(IsSurfelBoundaryPixel(labels, u, v),
                  ReferenceBoundary(labels, u, v))
            << w << " x " << h << " pixel " << i;
        if (IsSurfelBoundaryPixel(labels, u, v)) expected.push_back(i);
      }
      EXPECT_EQ(s.boundary, expected) << w << " x " << h << " surfel " << s.id;
      labelled += s.pixels.size();
    }
    EXPECT_EQ(labelled,
              frame.size() - std::count(labels.data().begin(),
                                        labels.data().end(), kUnlabeled));
  }
}

}  // namespace
}  // namespace sg
