#include "algorithms/grasping/pixel_lab.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <set>

#include "algorithms/surfels/cie_lab.h"

namespace sg {
namespace {

// A 256 x 256 fronto-parallel plane at 1 m whose first row holds one colour
// of each 8-bit L that occurs (near-greys, found with RgbToLab8) and the rest a
// lattice of other colours, with a hole of invalid points and, below the first
// row, every 5th normal invalid: pixels with and without valid features.
struct Fixture {
  static constexpr int kSide = 256;
  Frame frame = Frame::Allocate("colours", kSide, kSide);
  NormalImage normals;
  PointFeatures features;

  Fixture() {
    normals.width = normals.height = kSide;
    normals.normals.resize(frame.size());
    for (int v = 0; v < kSide; ++v) {
      for (int u = 0; u < kSide; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * kSide + u;
        const int k = static_cast<int>(i);
        frame.colors[i] = Rgb8{std::uint8_t((k >> 10) * 4 + (k & 3) * 1),
                               std::uint8_t(((k >> 5) & 31) * 8 + 7 * (k & 1)),
                               std::uint8_t((k & 31) * 8 + 3 * ((k >> 1) & 1))};
        const bool hole = u > 100 && u < 140 && v > 100 && v < 140;
        frame.points[i] =
            hole ? Eigen::Vector3f::Constant(NAN)
                 : frame.intrinsics.BackProject(static_cast<float>(u),
                                                static_cast<float>(v), 1.0f);
        normals.normals[i] = hole || (v > 0 && i % 5 == 2)
                                 ? Eigen::Vector3f::Constant(NAN)
                                 : Eigen::Vector3f(0.0f, 0.0f, -1.0f);
      }
    }
    // One colour per 8-bit L in the first row: greys and colours within 3
    // of a grey, the first found for each L.
    std::array<bool, 256> found{};
    for (int g = 0; g < 256; ++g) {
      for (int d = 0; d < 343; ++d) {
        const int r = g + d % 7 - 3, gg = g + d / 7 % 7 - 3, b = g + d / 49 - 3;
        if (std::min({r, gg, b}) < 0 || std::max({r, gg, b}) > 255) continue;
        const Rgb8 c{std::uint8_t(r), std::uint8_t(gg), std::uint8_t(b)};
        std::uint8_t lab8[3];
        RgbToLab8(c, lab8);
        if (!found[lab8[0]]) found[lab8[0]] = true, frame.colors[lab8[0]] = c;
      }
    }
    // Every L the conversion gives: 8-bit L 4, 13 and 22 are never produced
    // (none of the 2^24 colours maps to them, with RgbToLab8 as with
    // OpenCV's cvtColor, checked once).
    EXPECT_EQ(std::count(found.begin(), found.end(), true), 253);
    EXPECT_TRUE(ComputePointFeatures(frame, normals, 5, &features).ok());
  }

  // OpenCV's 8-bit Lab of the whole frame, as the colour test used before.
  cv::Mat OpenCvLab() const {
    cv::Mat lab;
    cv::cvtColor(
        cv::Mat(kSide, kSide, CV_8UC3, const_cast<Rgb8*>(frame.colors.data())),
        lab, cv::COLOR_RGB2Lab);
    return lab;
  }
};

// Read from the features where they are valid, converted elsewhere, and
// without features: every pixel's bytes are cv::cvtColor's; the features
// path covers every value of 8-bit L the conversion produces (L is its only
// inexact decoding).
TEST(PixelLabTest, EqualsOpenCvWithAndWithoutFeatures) {
  const Fixture f;
  const cv::Mat expected = f.OpenCvLab();
  const PixelLab8 from_features(f.frame, &f.features),
      converted(f.frame, nullptr);
  ASSERT_TRUE(from_features.available());
  ASSERT_TRUE(converted.available());
  std::size_t mismatches = 0, with_features = 0;
  std::set<int> l_from_features;
  for (std::size_t i = 0; i < f.frame.size(); ++i) {
    const std::uint8_t* e = expected.ptr<std::uint8_t>() + 3 * i;
    const std::array<std::uint8_t, 3> a = from_features.At(i),
                                      b = converted.At(i);
    mismatches += std::memcmp(a.data(), e, 3) != 0;
    mismatches += std::memcmp(b.data(), e, 3) != 0;
    if (f.features.valid[i] != 0) {
      ++with_features;
      l_from_features.insert(a[0]);
    }
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_GT(with_features, f.frame.size() / 2);
  EXPECT_LT(with_features, f.frame.size() - 1000);  // the fallback is used
  EXPECT_EQ(l_from_features.size(), 253u);
}

// Features of another frame size are not read; a frame without colours has
// no Lab.
TEST(PixelLabTest, MismatchedFeaturesAndNoColours) {
  Fixture f;
  PointFeatures other = f.features;
  other.lab.resize(10);
  other.valid.resize(10);
  const cv::Mat expected = f.OpenCvLab();
  const PixelLab8 lab(f.frame, &other);
  ASSERT_TRUE(lab.available());
  const std::size_t last = f.frame.size() - 1;
  EXPECT_EQ(std::memcmp(lab.At(last).data(),
                        expected.ptr<std::uint8_t>() + 3 * last, 3),
            0);
  f.frame.colors.clear();
  EXPECT_FALSE(PixelLab8(f.frame, &f.features).available());
}

}  // namespace
}  // namespace sg
