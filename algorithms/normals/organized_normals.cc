#include "algorithms/normals/organized_normals.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "algorithms/normals/normal_rows.h"

namespace sg {
namespace {

// Pixels next to a discontinuity have no clean window; they copy the normal
// of the 8-neighbour on their own side of the edge (smallest depth change),
// wave by wave, so the normal field reaches up to the edge. Only the waiting
// pixels are visited, so the cost is proportional to the edge length.
// `todo` holds them in raster order. A waiting pixel's normal is NaN until
// it is filled, and every copy is of a valid normal, so "still waiting" and
// "no normal yet" are the same test on `todo`'s pixels, and a neighbour
// without a normal (waiting or none at all) is never a source.
void FillNearEdges(const Frame& frame, float factor, int waves,
                   std::vector<std::size_t>* todo_list, NormalImage* out) {
  const int w = frame.width, h = frame.height;
  std::vector<std::size_t>& todo = *todo_list;
  thread_local std::vector<std::pair<std::size_t, std::size_t>> copies;
  for (int wave = 0; wave < waves && !todo.empty(); ++wave) {
    copies.clear();
    for (const std::size_t i : todo) {
      const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
      const float zi = frame.points[i].z();
      float best_dz = factor * zi;
      std::size_t best = i;
      for (int dv = -1; dv <= 1; ++dv) {
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
          const std::size_t j = static_cast<std::size_t>(vv) * w + uu;
          if (!out->IsValid(j)) continue;
          const float dz = std::fabs(frame.points[j].z() - zi);
          if (dz <= best_dz) best_dz = dz, best = j;
        }
      }
      if (best != i) copies.emplace_back(i, best);
    }
    if (copies.empty()) break;
    for (const auto& [i, j] : copies) {
      out->normals[i] = out->normals[j];
      out->curvature[i] = out->curvature[j];
    }
    std::erase_if(todo, [&](std::size_t i) { return out->IsValid(i); });
  }
}

}  // namespace

bool NormalOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(support_radius_m > 0)) return fail("normals.support_radius_m must be > 0");
  if (min_half_window_px < 1) return fail("normals.min_half_window_px must be >= 1");
  if (max_half_window_px < min_half_window_px ||
      max_half_window_px > normals_detail::kMaxHalfWindowPx)
    return fail("normals.max_half_window_px must be in [min_half_window_px, 50]");
  if (!(max_depth_change_factor > 0))
    return fail("normals.max_depth_change_factor must be > 0");
  if (!(min_valid_fraction > 0 && min_valid_fraction <= 1))
    return fail("normals.min_valid_fraction must be in (0, 1]");
  return true;
}

std::size_t NormalImage::CountValid() const {
  return static_cast<std::size_t>(std::count_if(
      normals.begin(), normals.end(),
      [](const Eigen::Vector3f& n) { return std::isfinite(n.x()); }));
}

Status EstimateOrganizedNormals(const Frame& frame, const NormalOptions& options,
                                NormalImage* out) {
  std::string why;
  if (!options.IsValid(&why)) return InvalidArgumentError(why);
  if (!frame.IsConsistent() || frame.width == 0 || frame.height == 0) {
    return InvalidArgumentError("frame '" + frame.id +
                                "' is empty or its sizes disagree");
  }
  const std::size_t n = frame.size();
  out->width = frame.width;
  out->height = frame.height;
  // Every pixel is written below (NaN where there is no normal).
  out->normals.resize(n);
  out->curvature.resize(n);
  thread_local std::vector<std::size_t> near_edge;
  near_edge.clear();
  normals_detail::EstimateRowNormals(frame, options, out, &near_edge);
  FillNearEdges(frame, options.max_depth_change_factor, options.max_half_window_px + 1,
                &near_edge, out);
  return Status::Ok();
}

}  // namespace sg
