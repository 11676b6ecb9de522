#include "algorithms/surfels/two_pass_labeling.h"

#include <gtest/gtest.h>

#include <cstring>
#include <deque>
#include <set>

#include "algorithms/surfels/surfel_options.h"
#include "datasets/pcd_io.h"
#include "datasets/synthetic/test_scenes.h"
#include "tests/support/test_data.h"
#include "tests/support/test_scene_options.h"

namespace sg {
namespace {

// Features of a fronto-parallel plane, set by hand so each case is exact.
struct Grid {
  Frame frame;
  PointFeatures f;
  Grid(int w, int h) : frame(Frame::Allocate("grid", w, h)) {
    f.width = w, f.height = h;
    f.valid.assign(frame.size(), 1);
    f.beta_rad.assign(frame.size(), 0.0f);
    f.gamma_rad.assign(frame.size(), 2.5f);
    f.lab.assign(frame.size(), Eigen::Vector3f(50, 0, 0));
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) frame.points[Index(u, v)] = frame.intrinsics.BackProject(u, v, 1.0f);
  }
  std::size_t Index(int u, int v) const { return static_cast<std::size_t>(v) * frame.width + u; }
  void Invalidate(int u, int v) {
    frame.points[Index(u, v)].setConstant(std::numeric_limits<float>::quiet_NaN());
    f.valid[Index(u, v)] = 0;
  }
};

TEST(TwoPassLabelingTest, SmoothPlaneIsOneSegment) {
  Grid g(20, 10);
  std::vector<std::uint32_t> labels;
  std::uint32_t n = 0;
  ASSERT_TRUE(TwoPassLabeling(g.frame, g.f, {}, &labels, &n).ok());
  EXPECT_EQ(n, 1u);
  for (std::uint32_t l : labels) EXPECT_EQ(l, 1u);
}

// A U shape: the two arms get different provisional labels in the first
// pass and must be unified through the equivalence found at the bottom.
TEST(TwoPassLabelingTest, EquivalencesJoinTheArmsOfAU) {
  Grid g(9, 8);
  for (int v = 0; v < 6; ++v)
    for (int u = 3; u < 6; ++u) g.Invalidate(u, v);
  std::vector<std::uint32_t> labels;
  std::uint32_t n = 0;
  ASSERT_TRUE(TwoPassLabeling(g.frame, g.f, {}, &labels, &n).ok());
  EXPECT_EQ(n, 1u);
  EXPECT_EQ(labels[g.Index(4, 2)], 0u);
  EXPECT_EQ(labels[g.Index(0, 0)], labels[g.Index(8, 0)]);
}

TEST(TwoPassLabelingTest, DepthStepAndGammaStepSplit) {
  Grid g(20, 10);
  for (int v = 0; v < 10; ++v)
    for (int u = 10; u < 20; ++u) g.frame.points[g.Index(u, v)] *= 1.05f;  // 5 cm step
  std::vector<std::uint32_t> labels;
  std::uint32_t n = 0;
  ASSERT_TRUE(TwoPassLabeling(g.frame, g.f, {}, &labels, &n).ok());
  EXPECT_EQ(n, 2u);
  EXPECT_NE(labels[g.Index(9, 5)], labels[g.Index(10, 5)]);

  Grid h(20, 10);
  for (int v = 0; v < 10; ++v) h.f.gamma_rad[h.Index(15, v)] += 0.5f;
  for (int v = 0; v < 10; ++v)
    for (int u = 16; u < 20; ++u) h.f.gamma_rad[h.Index(u, v)] += 1.0f;
  ASSERT_TRUE(TwoPassLabeling(h.frame, h.f, {}, &labels, &n).ok());
  EXPECT_EQ(n, 3u);  // left part, the one-pixel column, right part
  EXPECT_EQ(labels[h.Index(0, 0)], 1u);  // raster order of first appearance
}

TEST(TwoPassLabelingTest, ComparatorNormalisesEachTerm) {
  Grid g(4, 1);
  ComparatorOptions o;
  // Same point: only the beta term, normalised by beta_scale_rad.
  g.f.beta_rad[1] = 2 * o.beta_scale_rad;
  g.frame.points[1] = g.frame.points[0];
  EXPECT_NEAR(ComparatorDistance(g.frame, g.f, o, 0, 1, 1.0f), 2.0f, 1e-5f);
  // Neighbouring pixels of a fronto-parallel plane: distance = footprint.
  const float z = g.frame.points[2].z();
  const float expected = (z / 525.0f) / LocalSpacingM(z, 1.0f, 525.0f, o.depth_step_per_m2);
  EXPECT_NEAR(ComparatorDistance(g.frame, g.f, o, 2, 3, 1.0f), expected, 1e-4f);
}

TEST(TwoPassLabelingTest, InvalidPixelsStayZeroAndMismatchFails) {
  Grid g(6, 6);
  g.Invalidate(2, 2);
  std::vector<std::uint32_t> labels;
  std::uint32_t n = 0;
  ASSERT_TRUE(TwoPassLabeling(g.frame, g.f, {}, &labels, &n).ok());
  EXPECT_EQ(labels[g.Index(2, 2)], 0u);
  g.f.valid.pop_back();
  EXPECT_EQ(TwoPassLabeling(g.frame, g.f, {}, &labels, &n).code(), StatusCode::kInvalidArgument);
}

// Plain reference for the labelling kernel: Eq. 1's links to the left,
// left-top and top neighbours (the kernel's float expression, operation for
// operation, so both see the same links), then a breadth-first flood fill
// over them, components numbered in raster order of their first pixel.
std::vector<std::uint32_t> ReferenceLabels(const Frame& frame, const PointFeatures& f,
                                           const ComparatorOptions& o, std::uint32_t* count) {
  const int w = frame.width, h = frame.height;
  auto linked = [&](int u, int v, int du, int dv) {  // (u, v) to (u + du, v + dv)
    const std::size_t i = static_cast<std::size_t>(v) * w + u;
    const std::size_t j = static_cast<std::size_t>(v + dv) * w + u + du;
    if (!f.valid[i] || !f.valid[j]) return false;
    const Eigen::Vector3f &p = frame.points[i], &q = frame.points[j];
    const float footprint = p.z() * (1.0f / frame.intrinsics.fx_px);
    const float step = o.depth_step_per_m2 * p.z() * p.z();
    const float factor = du != 0 && dv != 0 ? std::numbers::sqrt2_v<float> : 1.0f;
    const float inv = 1.0f / ((du != 0 && dv != 0 ? factor * footprint : footprint) + step);
    const float dx = p.x() - q.x(), dy = p.y() - q.y(), dz = p.z() - q.z();
    const float dp2 = (dx * dx + dy * dy + dz * dz) * (inv * inv);
    const float db = (f.beta_rad[i] - f.beta_rad[j]) * (1.0f / o.beta_scale_rad);
    const float dg = (f.gamma_rad[i] - f.gamma_rad[j]) * (1.0f / o.gamma_scale_rad);
    return dp2 + db * db + dg * dg < o.threshold * o.threshold;
  };
  std::vector<std::uint32_t> labels(frame.size(), 0);
  *count = 0;
  for (std::size_t seed = 0; seed < frame.size(); ++seed) {
    if (!f.valid[seed] || labels[seed] != 0) continue;
    labels[seed] = ++*count;
    std::deque<std::size_t> queue{seed};
    while (!queue.empty()) {
      const int u = static_cast<int>(queue.front() % w), v = static_cast<int>(queue.front() / w);
      queue.pop_front();
      // The three backward links of (u, v) and the three forward ones (the
      // backward links of its right, bottom-right... neighbours).
      const int links[6][4] = {{-1, 0, 0, 0}, {-1, -1, 0, 0}, {0, -1, 0, 0},
                               {1, 0, 1, 0},  {1, 1, 1, 1},   {0, 1, 0, 1}};
      for (const auto& l : links) {
        const int uu = u + l[0], vv = v + l[1];
        if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
        // A forward link is the neighbour's backward link.
        const bool ok = l[2] == 0 && l[3] == 0 ? linked(u, v, l[0], l[1])
                                                : linked(uu, vv, -l[0], -l[1]);
        const std::size_t j = static_cast<std::size_t>(vv) * w + uu;
        if (ok && labels[j] == 0) labels[j] = *count, queue.push_back(j);
      }
    }
  }
  return labels;
}

void ExpectSameAsReference(const Frame& frame, const std::string& name) {
  const SurfelOptions o;
  NormalImage normals;
  PointFeatures f;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, o.normals, &normals).ok()) << name;
  ASSERT_TRUE(ComputePointFeatures(frame, normals, o.sigma_px, &f).ok()) << name;
  std::vector<std::uint32_t> labels;
  std::uint32_t n = 0, reference_n = 0;
  ASSERT_TRUE(TwoPassLabeling(frame, f, o.comparator, &labels, &n).ok()) << name;
  const std::vector<std::uint32_t> reference = ReferenceLabels(frame, f, o.comparator, &reference_n);
  EXPECT_EQ(n, reference_n) << name;
  EXPECT_GT(n, 100u) << name;  // many segments, so many equivalences were resolved
  std::size_t differ = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) differ += labels[i] != reference[i];
  EXPECT_EQ(differ, 0u) << name;
  // The fused call gives the same bits: features (NaNs included) and labels.
  PointFeatures fused_f;
  std::vector<std::uint32_t> fused_labels;
  std::uint32_t fused_n = 0;
  StageTimings timings;
  ASSERT_TRUE(ComputeFeaturesAndTwoPass(frame, normals, o.sigma_px, o.comparator, &fused_f,
                                        &fused_labels, &fused_n, &timings)
                  .ok())
      << name;
  EXPECT_EQ(fused_n, n) << name;
  EXPECT_EQ(fused_labels, labels) << name;
  EXPECT_EQ(fused_f.valid, f.valid) << name;
  auto same_bits = [](const void* a, const void* b, std::size_t bytes) {
    return std::memcmp(a, b, bytes) == 0;
  };
  EXPECT_TRUE(same_bits(fused_f.beta_rad.data(), f.beta_rad.data(), 4 * f.beta_rad.size()));
  EXPECT_TRUE(same_bits(fused_f.gamma_rad.data(), f.gamma_rad.data(), 4 * f.gamma_rad.size()));
  EXPECT_TRUE(same_bits(fused_f.lab.data(), f.lab.data(), 12 * f.lab.size()));
  ASSERT_EQ(timings.size(), 2u);
  EXPECT_EQ(timings[0].stage, "features");
  EXPECT_EQ(timings[1].stage, "two_pass");
}

TEST(TwoPassLabelingTest, EqualsAFloodFillOnRealAndGeneratedFrames) {
  const synth::TestSceneOptions noisy = testing::NoisyKinectCentre(3);
  ExpectSameAsReference(synth::MakeSmallBoxOnBox(noisy), "generated small box on box");
  SG_REQUIRE_SHARED_DATA(data);
  Frame frame;
  ASSERT_TRUE(ReadPcd((data / "osd-learn" / "learn0.pcd").string(), &frame).ok());
  ExpectSameAsReference(frame, "learn0");
}

}  // namespace
}  // namespace sg
