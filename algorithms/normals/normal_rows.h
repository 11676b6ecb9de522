// Internal to algorithms/normals: the row passes of EstimateOrganizedNormals
// (organized_normals.h has the method). The frame is streamed row by row:
// per output row, the window covariances (normal_windows.cc: depth
// discontinuities, integral rows of the moments, depth-dependent box sums)
// and then the normals from them (normal_eigen.cc). Nothing frame-sized is
// kept but the outputs and the list of pixels left for NearEdgeFill.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "algorithms/core/frame.h"
#include "algorithms/normals/organized_normals.h"

namespace sg::normals_detail {

// Bound of NormalOptions::max_half_window_px (sizes the per-row tables).
inline constexpr int kMaxHalfWindowPx = 50;

// Pixels next to a discontinuity have no clean window; they copy the normal
// of the 8-neighbour on their own side of the edge (smallest depth change,
// within max_depth_change_factor * z), wave by wave, so the normal field
// reaches up to the edge. Each wave reads the state the previous one left
// (all of a wave's copies are made after its scan). A waiting pixel's
// normal is NaN until it is filled and every copy is of a valid normal, so
// "still waiting" and "no normal yet" are the same test. The first wave runs
// one row behind the row pass, while the rows' normals and points are in
// cache (the scan of row v - 1 once row v has its normals; row v - 2's
// copies made after it, since rows v - 3 and v - 1 are scanned by then);
// the later waves, over the few pixels left, run after the last row
// (organized_normals.cc).
class NearEdgeFill {
 public:
  NearEdgeFill(const Frame& frame, float depth_change_factor, NormalImage* out);
  // The row pass appends the waiting pixels here, in raster order.
  std::vector<std::size_t>* Waiting() { return &todo_; }
  // Rows 0..v have their normals from the row pass (call for v = 0, 1, ...).
  void RowDone(int v);
  // After the last row: the rest of the first wave, then waves 2..`waves`.
  void Finish(int waves);

 private:
  // The source of waiting pixel i's copy in the present state, i if none.
  std::size_t Source(std::size_t i) const;
  void Apply(std::vector<std::pair<std::size_t, std::size_t>>* copies);

  const Frame& frame_;
  float factor_;
  NormalImage* out_;
  std::vector<std::size_t>& todo_;
  // Copies of the first wave not yet made (rows v - 2 and v - 1).
  std::vector<std::pair<std::size_t, std::size_t>>& previous_;
  std::vector<std::pair<std::size_t, std::size_t>>& current_;
  std::size_t scanned_ = 0;  // todo_[0, scanned_) had their first-wave scan
};

// Writes every pixel's normal and curvature into `out` (sized by the
// caller; NaN where there is no normal) and hands the valid pixels whose
// window could not be kept clean of depth discontinuities even at the
// smallest half-size to `fill` (their normal is NaN here), calling its
// RowDone after each row. Options must be valid.
void EstimateRowNormals(const Frame& frame, const NormalOptions& options, NormalImage* out,
                        NearEdgeFill* fill);

// The edge mask of a pixel row of depths z: edge[u] = 1 where any of the
// pixel's four 4-neighbour pairs is a depth discontinuity (|zi - zj| >
// factor * min(zi, zj)). `below`: the next row's depths (nullptr for the
// last row), whose jumps are written to down[u]; `up`: the row above's
// down jumps (zeros for the first row) (normal_edge_distance.cc).
void EdgeMaskOfRow(int w, const float* z, const float* below, float factor,
                   const std::uint8_t* up, std::uint8_t* down, std::uint8_t* edge);

// dist[u] = the chessboard distance from pixel (u, v) of an output row to
// the nearest depth-discontinuity pixel, capped at max_half + 1 (so a window
// of half-size h around it holds no such pixel iff h < dist[u]).
// mask_rows[k] is the edge mask (0 / 1 per pixel) of pixel row
// v - max_half + k for k = 0 .. 2 max_half, nullptr for rows outside the
// image; `column` is scratch of w + 2 max_half bytes (normal_edge_distance.cc).
void EdgeDistances(int w, int max_half, const std::uint8_t* const* mask_rows,
                   std::uint8_t* column, std::uint8_t* dist);

// half[u] (> 0: the depth-dependent half-size of a valid point, 0: invalid)
// becomes the largest half-size <= it whose window holds no discontinuity
// pixel, min(half[u], dist[u] - 1), or -1 when that is below min_half.
void LimitHalvesByEdges(int w, int min_half, const std::uint8_t* dist, std::int32_t* half);

// The normals of one row of `w` pixels from its window covariances: `cov`
// holds 4 w floats, a b c d of each pixel in turn (a = xx, b = xy, c = xz,
// d = yy), then 2 w floats, e f of each pixel (e = yz, f = zz);
// `has_window` 1.0 where the covariance is set (0: no normal, the values
// are stale), `xyz` the row's points (to orient the normals towards
// the camera). `scratch` holds 3 * w floats. Writes `w` AoS normals (x y z,
// unit, towards the camera; NaN where there is none) and curvatures.
void RowNormalsFromCovariance(int w, const float* cov, const float* has_window,
                              const float* xyz, float* scratch, float* out_xyz,
                              float* out_curvature);

}  // namespace sg::normals_detail
