// Internal to algorithms/normals: the row passes of EstimateOrganizedNormals
// (organized_normals.h has the method). The frame is streamed row by row:
// per output row, the window covariances (normal_windows.cc: depth
// discontinuities, integral rows of the moments, depth-dependent box sums)
// and then the normals from them (normal_eigen.cc). Nothing frame-sized is
// kept but the outputs and the list of pixels left for FillNearEdges.
#pragma once

#include <cstddef>
#include <vector>

#include "algorithms/core/frame.h"
#include "algorithms/normals/organized_normals.h"

namespace sg::normals_detail {

// Bound of NormalOptions::max_half_window_px (sizes the per-row tables).
inline constexpr int kMaxHalfWindowPx = 50;

// Writes every pixel's normal and curvature into `out` (sized by the
// caller; NaN where there is no normal) and appends, in raster order, the
// valid pixels whose window could not be kept clean of depth
// discontinuities even at the smallest half-size (their normal is NaN here;
// FillNearEdges copies one from a neighbour). Options must be valid.
void EstimateRowNormals(const Frame& frame, const NormalOptions& options, NormalImage* out,
                        std::vector<std::size_t>* near_edge);

// The normals of one row of `w` pixels from its window covariances: `cov`
// holds 6 arrays of `w` floats (a = xx, b = xy, c = xz, d = yy, e = yz,
// f = zz), `has_window` 1.0 where the covariance is set (0: no normal, the
// values are stale), `xyz` the row's points (to orient the normals towards
// the camera). `scratch` holds 3 * w floats. Writes `w` AoS normals (x y z,
// unit, towards the camera; NaN where there is none) and curvatures.
void RowNormalsFromCovariance(int w, const float* cov, const float* has_window,
                              const float* xyz, float* scratch, float* out_xyz,
                              float* out_curvature);

}  // namespace sg::normals_detail
