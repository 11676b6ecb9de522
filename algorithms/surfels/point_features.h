// Per-point features of Sec. 3.1, one value per pixel (i = v * width + u):
//   beta_n  (Eq. 3): mean angle acos(n_i . n_j) between the normal of i and
//           the valid normals j of the sigma x sigma pixel window around i
//           (centre excluded), radians in [0, pi];
//   gamma_n (Eq. 4): atan2(|n_i x v_c|, n_i . v_c), the angle between the
//           normal and the ray v_c from the camera centre to the point,
//           radians in [0, pi] (normals face the camera, so > pi/2);
//   lab:    CIE L*a*b* (D65, sRGB input; L in [0, 100], a, b ~ [-128, 127]),
//           the values of OpenCV's 8-bit conversion (cie_lab.h).
// A pixel is valid when its point and normal are; invalid pixels hold NaN.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "algorithms/core/frame.h"
#include "algorithms/core/status.h"
#include "algorithms/normals/organized_normals.h"

namespace sg {

struct PointFeatures {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> valid;   // 1 where point and normal are valid
  std::vector<float> beta_rad;       // Eq. 3
  std::vector<float> gamma_rad;      // Eq. 4
  std::vector<Eigen::Vector3f> lab;  // CIE Lab
};

// sigma_px: odd window side of Eq. 3. Fails when sizes disagree or sigma_px
// is not odd and >= 3.
Status ComputePointFeatures(const Frame& frame, const NormalImage& normals,
                            int sigma_px, PointFeatures* features);

// The same, calling row_done(v) for v = 0, 1, ... as soon as row v of every
// output (and every row above it) is final, for a consumer that streams the
// rows while they are in cache (ComputeFeaturesAndTwoPass). Rows below v
// may be partly written at that point.
Status ComputePointFeatures(const Frame& frame, const NormalImage& normals,
                            int sigma_px, PointFeatures* features,
                            const std::function<void(int)>& row_done);

// CIE Lab of every pixel (OpenCV's 8-bit sRGB -> Lab values, D65; cie_lab.h), rescaled to
// L in [0, 100] and a, b centred on 0. Exposed for tests and baselines.
void ComputeLab(const Frame& frame, std::vector<Eigen::Vector3f>* lab);

}  // namespace sg
