// The streamed, vectorised estimator (normal_windows.cc, normal_eigen.cc,
// organized_normals.cc) against a plain reference written from the method's
// definition: a full-frame depth-discontinuity mask, a full integral image
// of the moments, a scalar window loop, the adjugate + power-step normal and
// the fill next to edges with explicit pending flags. The arithmetic of each
// quantity is the definition's (double moments, box sums ((d - b) - c) + a,
// float covariance and normal), so the two must agree bit for bit on every
// pixel, whatever clone (AVX-512, AVX2, SSE2) the machine runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "algorithms/normals/organized_normals.h"
#include "datasets/pcd_io.h"
#include "datasets/synthetic/test_scenes.h"
#include "tests/support/test_data.h"

namespace sg {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
using Moments = std::array<double, 10>;  // N X Y Z XX XY XZ YY YZ ZZ

bool Jump(float zi, float zj, float factor) {
  return std::fabs(zi - zj) > factor * std::min(zi, zj);
}

// The normal of covariance (a b c / b d e / c e f): the largest column of
// the adjugate, one power step, oriented against p; NaN when line-like.
void PlainNormal(const float k[6], const Eigen::Vector3f& p, Eigen::Vector3f* n,
                 float* curv) {
  const float a = k[0], b = k[1], c = k[2], d = k[3], e = k[4], f = k[5];
  const float adj[3][3] = {{d * f - e * e, c * e - b * f, b * e - c * d},
                           {c * e - b * f, a * f - c * c, b * c - a * e},
                           {b * e - c * d, b * c - a * e, a * d - b * b}};
  int col = 0;
  float best = -1;
  for (int j = 0; j < 3; ++j) {
    const float s =
        adj[0][j] * adj[0][j] + (adj[1][j] * adj[1][j] + adj[2][j] * adj[2][j]);
    if (j == 0 || s > best) best = s, col = j;
  }
  const float trace = (a + d) + f;
  if (!(best > 1e-12f * (trace * trace) * (trace * trace))) {
    *n = Eigen::Vector3f::Constant(kNaN), *curv = kNaN;
    return;
  }
  const float scale = 1.0f / std::sqrt(best);
  float v[3], w[3];
  for (int i = 0; i < 3; ++i) v[i] = adj[i][col] * scale;
  for (int i = 0; i < 3; ++i)
    w[i] = adj[i][0] * v[0] + (adj[i][1] * v[1] + adj[i][2] * v[2]);
  const float norm =
      1.0f / std::sqrt(w[0] * w[0] + (w[1] * w[1] + w[2] * w[2]));
  for (float& x : w) x *= norm;
  const float cx = a * w[0] + (b * w[1] + c * w[2]),
              cy = b * w[0] + (d * w[1] + e * w[2]),
              cz = c * w[0] + (e * w[1] + f * w[2]);
  const float rayleigh = (w[0] * cx + (w[1] * cy + w[2] * cz)) / trace;
  const float flip =
      (w[0] * p.x() + (w[1] * p.y() + w[2] * p.z())) > 0 ? -1.0f : 1.0f;
  *n = Eigen::Vector3f(w[0] * flip, w[1] * flip, w[2] * flip);
  *curv = trace > 0 ? rayleigh : 0.0f;
}

// The estimator written plainly over full-frame arrays.
NormalImage PlainNormals(const Frame& frame, const NormalOptions& o) {
  const int w = frame.width, h = frame.height;
  auto at = [&](int u, int v) { return static_cast<std::size_t>(v) * w + u; };
  std::vector<int> edge(frame.size(), 0);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const float z = frame.points[at(u, v)].z();
      const bool right = u + 1 < w && Jump(z, frame.points[at(u + 1, v)].z(),
                                           o.max_depth_change_factor);
      const bool down = v + 1 < h && Jump(z, frame.points[at(u, v + 1)].z(),
                                          o.max_depth_change_factor);
      if (right) edge[at(u, v)] = edge[at(u + 1, v)] = 1;
      if (down) edge[at(u, v)] = edge[at(u, v + 1)] = 1;
    }
  }
  // Integral images: I[r][c] sums pixel rows < r, columns < c; each row's
  // running sum is added to the integral row above, channel by channel.
  const std::size_t stride = w + 1;
  std::vector<Moments> I((h + 1) * stride, Moments{});
  std::vector<int> E((h + 1) * stride, 0);
  for (int r = 1; r <= h; ++r) {
    Moments run{};
    int edge_run = 0;
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3f& q = frame.points[at(u, r - 1)];
      const bool valid = Frame::IsValidPoint(q);
      const double x = valid ? q.x() : 0.0, y = valid ? q.y() : 0.0,
                   z = valid ? q.z() : 0.0;
      const double terms[10] = {
          valid ? 1.0 : 0.0, x, y, z, x * x, x * y, x * z, y * y, y * z, z * z};
      for (int k = 0; k < 10; ++k) {
        run[k] += terms[k];
        I[r * stride + u + 1][k] = run[k] + I[(r - 1) * stride + u + 1][k];
      }
      edge_run += edge[at(u, r - 1)];
      E[r * stride + u + 1] = edge_run + E[(r - 1) * stride + u + 1];
    }
  }
  NormalImage out;
  out.width = w, out.height = h;
  out.normals.assign(frame.size(), Eigen::Vector3f::Constant(kNaN));
  out.curvature.assign(frame.size(), kNaN);
  std::vector<char> pending(frame.size(), 0);
  const float radius_px = o.support_radius_m * frame.intrinsics.fx_px;
  const float noise_px2_per_m =
      o.target_noise_rad > 0 ? std::sqrt(3.0f) * o.axial_noise_per_m * frame.intrinsics.fx_px /
                                   (2.0f * o.target_noise_rad)
                             : 0.0f;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3f& p = frame.points[at(u, v)];
      if (!Frame::IsValidPoint(p)) continue;
      const float noise_half = std::sqrt(std::max(noise_px2_per_m * p.z(), 0.0f)) - 0.5f;
      const float q = std::min(
          std::max(std::max(radius_px / p.z(), noise_half) + 0.5f, float(o.min_half_window_px)),
          float(o.max_half_window_px));
      int half = static_cast<int>(q), u0 = 0, u1 = 0, v0 = 0, v1 = 0;
      for (; half >= o.min_half_window_px; --half) {  // shrink away from edges
        u0 = std::max(0, u - half), u1 = std::min(w - 1, u + half);
        v0 = std::max(0, v - half), v1 = std::min(h - 1, v + half) + 1;
        if (E[v1 * stride + u1 + 1] - E[v1 * stride + u0] -
                E[v0 * stride + u1 + 1] + E[v0 * stride + u0] ==
            0) {
          break;
        }
      }
      if (half < o.min_half_window_px) {
        pending[at(u, v)] = 1;
        continue;
      }
      Moments m;
      for (int k = 0; k < 10; ++k) {
        m[k] = ((I[v1 * stride + u1 + 1][k] - I[v0 * stride + u1 + 1][k]) -
                I[v1 * stride + u0][k]) +
               I[v0 * stride + u0][k];
      }
      const double area = static_cast<double>(2 * half + 1) * (2 * half + 1);
      if (m[0] < std::max(3.0, o.min_valid_fraction * area)) continue;
      const double inv = 1.0 / m[0], mx = m[1] * inv, my = m[2] * inv,
                   mz = m[3] * inv;
      const float k6[6] = {
          float(m[4] * inv - mx * mx), float(m[5] * inv - mx * my),
          float(m[6] * inv - mx * mz), float(m[7] * inv - my * my),
          float(m[8] * inv - my * mz), float(m[9] * inv - mz * mz)};
      PlainNormal(k6, p, &out.normals[at(u, v)], &out.curvature[at(u, v)]);
    }
  }
  // Pending pixels copy the normal of the 8-neighbour with the smallest
  // depth change (within the discontinuity bound), wave by wave.
  for (int wave = 0; wave <= o.max_half_window_px; ++wave) {
    std::vector<std::pair<std::size_t, std::size_t>> copies;
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        if (!pending[at(u, v)]) continue;
        const float zi = frame.points[at(u, v)].z();
        float best_dz = o.max_depth_change_factor * zi;
        std::size_t best = at(u, v);
        for (int dv = -1; dv <= 1; ++dv) {
          for (int du = -1; du <= 1; ++du) {
            const int uu = u + du, vv = v + dv;
            if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
            if (pending[at(uu, vv)] ||
                !std::isfinite(out.normals[at(uu, vv)].x()))
              continue;
            const float dz = std::fabs(frame.points[at(uu, vv)].z() - zi);
            if (dz <= best_dz) best_dz = dz, best = at(uu, vv);
          }
        }
        if (best != at(u, v)) copies.emplace_back(at(u, v), best);
      }
    }
    for (const auto& [i, j] : copies) {
      out.normals[i] = out.normals[j], out.curvature[i] = out.curvature[j],
      pending[i] = 0;
    }
  }
  return out;
}

// Bitwise equality of every normal and curvature (NaN included).
void ExpectSameBits(const NormalImage& a, const NormalImage& b) {
  ASSERT_EQ(a.normals.size(), b.normals.size());
  std::size_t differ = 0, first = 0;
  for (std::size_t i = 0; i < a.normals.size(); ++i) {
    if (std::memcmp(a.normals[i].data(), b.normals[i].data(),
                    3 * sizeof(float)) != 0 ||
        std::memcmp(&a.curvature[i], &b.curvature[i], sizeof(float)) != 0) {
      if (differ++ == 0) first = i;
    }
  }
  EXPECT_EQ(differ, 0u) << "first at pixel " << first;
}

TEST(NormalWindowsTest, EqualsThePlainReferenceOnANoisyGeneratedFrame) {
  synth::TestSceneOptions scene;  // 320 x 240 (half the Kinect's focal length)
  scene.width = 320, scene.height = 240;
  scene.intrinsics = {262.5f, 262.5f, 159.5f, 119.5f};
  scene.sensor_model = synth::SensorModelOptions();
  scene.seed = 3;
  Frame frame = synth::MakeSmallBoxOnBox(scene);
  // Non-finite x or y at a few valid-depth pixels, and a hole.
  frame.points[1000].x() = std::numeric_limits<float>::infinity();
  frame.points[30000].y() = kNaN;
  for (int i = 0; i < 40; ++i) frame.points[120 * 320 + 140 + i].z() = kNaN;
  NormalImage ours;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, {}, &ours).ok());
  ASSERT_GT(ours.CountValid(), frame.size() / 2);
  ExpectSameBits(ours, PlainNormals(frame, {}));
  // Other window bounds (another ring size and smallest half-size).
  NormalOptions wide;
  wide.min_half_window_px = 2, wide.max_half_window_px = 9,
  wide.support_radius_m = 0.012f;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, wide, &ours).ok());
  ExpectSameBits(ours, PlainNormals(frame, wide));
  // The noise-adaptive window (3-4 px at this focal length and depth, where
  // the metric window is 1-2 px).
  NormalOptions adaptive;
  adaptive.target_noise_rad = 0.02f;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, adaptive, &ours).ok());
  ExpectSameBits(ours, PlainNormals(frame, adaptive));
}

// A noisy 160x120 box on a box (the crop tests' source frame) and the wide
// options they run beside the defaults (half-sizes 1-9).
Frame NoisyBoxOnBox(std::uint64_t seed) {
  synth::TestSceneOptions scene;
  scene.width = 160, scene.height = 120;
  scene.intrinsics = {131.25f, 131.25f, 79.5f, 59.5f};
  scene.sensor_model = synth::SensorModelOptions();
  scene.seed = seed;
  return synth::MakeSmallBoxOnBox(scene);
}

NormalOptions WideCropOptions() {
  NormalOptions wide;
  wide.min_half_window_px = 1, wide.max_half_window_px = 9;
  wide.support_radius_m = 0.03f;
  return wide;
}

// Frames narrower than a window (both column clamps of one window, a one-
// pixel-wide mask row), windows clipped by a row's ends on either side, and
// an odd number of rows.
TEST(NormalWindowsTest, EqualsThePlainReferenceOnNarrowCrops) {
  const Frame full = NoisyBoxOnBox(5);
  const NormalOptions wide = WideCropOptions();
  for (const int crop_w : {1, 2, 5, 12, 23}) {
    Frame crop;
    // An odd height: the last integral row is built alone (rows are built
    // in pairs).
    crop.width = crop_w, crop.height = full.height - 1, crop.intrinsics = full.intrinsics;
    for (int v = 0; v < crop.height; ++v) {
      for (int u = 0; u < crop_w; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * full.width + 60 + u;
        crop.points.push_back(full.points[i]), crop.colors.push_back(full.colors[i]);
      }
    }
    for (const NormalOptions& o : {NormalOptions{}, wide}) {
      NormalImage ours;
      ASSERT_TRUE(EstimateOrganizedNormals(crop, o, &ours).ok()) << crop_w;
      if (crop_w >= 5) {
        EXPECT_GT(ours.CountValid(), crop.size() / 4) << crop_w;
      }
      ExpectSameBits(ours, PlainNormals(crop, o));
    }
  }
}

// Frames of 1-7 rows (shorter than the integral ring): the points and depths
// of a row are read one row ahead of its integral row (the edge mask of a
// row needs the next row's depths), so the first and last rows are their own
// cases.
TEST(NormalWindowsTest, EqualsThePlainReferenceOnShortCrops) {
  const Frame full = NoisyBoxOnBox(7);
  const NormalOptions wide = WideCropOptions();
  // Crops across the boxes' edges (a depth jump between the last two rows
  // is one of the cases).
  for (const int top : {10, 30, 50, 70, 90, 110}) {
    for (const int crop_h : {1, 2, 3, 7}) {
      Frame crop;
      crop.width = full.width, crop.height = crop_h, crop.intrinsics = full.intrinsics;
      const std::size_t first = static_cast<std::size_t>(top) * full.width;
      const std::size_t n = static_cast<std::size_t>(crop_h) * full.width;
      crop.points.assign(full.points.begin() + first, full.points.begin() + first + n);
      crop.colors.assign(full.colors.begin() + first, full.colors.begin() + first + n);
      for (const NormalOptions& o : {NormalOptions{}, wide}) {
        NormalImage ours;
        ASSERT_TRUE(EstimateOrganizedNormals(crop, o, &ours).ok()) << top << " " << crop_h;
        ExpectSameBits(ours, PlainNormals(crop, o));
      }
    }
  }
}

// Half-sizes that grow and shrink from row to row: the integral rows are
// built only as far as each row's largest half-size while the edge masks
// run max_half rows ahead, so a row whose windows are smaller than the next
// rows', rows with no valid point (largest half 0) and the ring's wrap
// with the integral lagging are each cases. The depth ramps by 1.5 % a row
// (below max_depth_change_factor), nearest at row 60.
TEST(NormalWindowsTest, EqualsThePlainReferenceWhereHalfSizesVaryByRow) {
  Frame frame;
  frame.width = 96, frame.height = 121;
  frame.intrinsics = {262.5f, 262.5f, 47.5f, 60.0f};
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const float z = 0.2f * std::pow(1.015f, static_cast<float>(std::abs(v - 60))) *
                      (1.0f + 0.001f * static_cast<float>(u));
      const bool hole = v == 20 || v == 21 || v == 95 || (v == 40 && u > 10);
      frame.points.emplace_back(hole ? kNaN : (u - 47.5f) * z / 262.5f,
                                hole ? kNaN : (v - 60.0f) * z / 262.5f, hole ? kNaN : z);
      frame.colors.push_back({128, 128, 128});
    }
  }
  NormalOptions wide;
  wide.min_half_window_px = 1, wide.max_half_window_px = 9;
  wide.support_radius_m = 0.01f;
  for (const NormalOptions& o : {NormalOptions{}, wide}) {
    NormalImage ours;
    ASSERT_TRUE(EstimateOrganizedNormals(frame, o, &ours).ok());
    EXPECT_GT(ours.CountValid(), frame.size() / 2);
    ExpectSameBits(ours, PlainNormals(frame, o));
  }
}

TEST(NormalWindowsTest, EqualsThePlainReferenceOnARealFrame) {
  SG_REQUIRE_SHARED_DATA(data);
  Frame frame;
  ASSERT_TRUE(
      ReadPcd((data / "real" / "milk_cartoon_all_small_clorox.pcd").string(),
              &frame)
          .ok());
  NormalImage ours;
  ASSERT_TRUE(EstimateOrganizedNormals(frame, {}, &ours).ok());
  const NormalImage plain = PlainNormals(frame, {});
  ExpectSameBits(ours, plain);
  // The definition's other two properties: unit normals towards the camera.
  std::size_t valid = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!ours.IsValid(i)) continue;
    ++valid;
    ASSERT_LE(ours.normals[i].dot(frame.points[i]), 0.0f) << i;
    ASSERT_NEAR(ours.normals[i].norm(), 1.0f, 1e-5f) << i;
  }
  EXPECT_GT(valid, frame.CountValid() / 2);
}

}  // namespace
}  // namespace sg
