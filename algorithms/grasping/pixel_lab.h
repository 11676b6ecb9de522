// The 8-bit CIE Lab of a frame's pixels, for the grasp stage's colour test
// (GraspOptions::protrusion_colour_lab, support_protrusions.h), on OpenCV's
// 8-bit scale: L * 255 / 100, a + 128, b + 128, each 0..255 (cv::cvtColor
// with COLOR_RGB2Lab gives the same bytes).
//
// The surfel stage already holds this Lab for every pixel with valid
// features (PointFeatures::lab, cie_lab.h: OpenCV's 8-bit formula, rescaled
// to L in [0, 100] and a, b centred on 0). Where those features are given
// and valid the value is read back from them; elsewhere (pixels without a
// valid normal, callers without features such as the baselines' grasp
// selection) it is converted from the pixel's colour with RgbToLab8, the
// same formula. So the bytes never depend on where they came from, and no
// full-frame conversion is made. This class is the grasp stage's only
// reader of PointFeatures' Lab.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "algorithms/core/frame.h"
#include "algorithms/surfels/cie_lab.h"
#include "algorithms/surfels/point_features.h"

namespace sg {

class PixelLab8 {
 public:
  // `features`: the surfel stage's features of `frame`, or null. Features of
  // another size are not used (every pixel is converted from its colour).
  // Both must outlive this object.
  PixelLab8(const Frame& frame, const PointFeatures* features);

  // False when the frame has no colours (one per pixel): no colour test.
  bool available() const { return available_; }

  // L, a, b of pixel i < frame.size(), 8-bit as above; requires available().
  // Inline: it is called once per candidate pixel of the colour test.
  std::array<std::uint8_t, 3> At(std::size_t i) const {
    std::array<std::uint8_t, 3> out;
    if (features_ != nullptr && features_->valid[i] != 0) {
      // RgbToLab stored float(L8) * (100 / 255), float(a8) - 128 and
      // float(b8) - 128: a and b are exact, and L8 * (1 + ~1e-7) rounds
      // back to L8 (L8 <= 255: the error is below 1e-4).
      const Eigen::Vector3f& lab = features_->lab[i];
      out[0] = static_cast<std::uint8_t>(std::lrint(lab.x() * (255.0 / 100.0)));
      out[1] = static_cast<std::uint8_t>(std::lrint(lab.y() + 128.0f));
      out[2] = static_cast<std::uint8_t>(std::lrint(lab.z() + 128.0f));
      return out;
    }
    RgbToLab8(frame_->colors[i], out.data());
    return out;
  }

 private:
  const Frame* frame_;
  const PointFeatures* features_;  // null when absent or of another size
  bool available_;
};

}  // namespace sg
