// Frame: one organized RGB-D capture, the input of every method. Produced
// only by datasets/ (loaders, the synthetic generator). Pixel i = v * width +
// u names the same pixel in points, colors and every label image.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/core/camera.h"
#include "algorithms/core/ground_truth.h"

namespace sg {

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb8&, const Rgb8&) = default;
};

struct Frame {
  std::string id;
  int width = 0;
  int height = 0;
  // Camera-frame points in metres; an invalid pixel has NaN coordinates.
  // A point with any non-finite coordinate (NaN or +-inf in x, y or z) is
  // invalid, whatever the other coordinates hold.
  std::vector<Eigen::Vector3f> points;
  std::vector<Rgb8> colors;
  CameraIntrinsics intrinsics;
  FrameGroundTruth ground_truth;

  // Allocates width x height invalid, black pixels.
  static Frame Allocate(std::string id, int width, int height);

  std::size_t size() const { return points.size(); }
  // Whether point `p` is a valid measurement: x, y and z all finite.
  static bool IsValidPoint(const Eigen::Vector3f& p) {
    return std::isfinite(p.x()) && std::isfinite(p.y()) &&
           std::isfinite(p.z());
  }
  bool IsValid(std::size_t i) const { return IsValidPoint(points[i]); }
  // Number of valid pixels (IsValid).
  std::size_t CountValid() const;

  // Structural invariants: sizes agree with width x height.
  bool IsConsistent() const;
};

}  // namespace sg
