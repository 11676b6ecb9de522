#include "algorithms/surfels/fragments.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sg {
namespace {

constexpr std::uint32_t kPending = std::numeric_limits<std::uint32_t>::max();

// A core pixel has its whole (2r+1)^2 patch inside its segment. Runs of
// equal labels along rows give the row-core pixels (r equal labels on each
// side); a pixel is core when r row-core pixels of its segment lie above and
// below it. Both run counts are kept row by row (capped at r + 1), so the
// whole count is O(N) in raster order whatever the patch size.
std::vector<std::uint32_t> CountCorePixels(int w, int h,
                                           const std::vector<std::uint32_t>& seg,
                                           std::uint32_t num, int r) {
  const std::size_t n = seg.size();
  const int cap = std::min(r + 1, 255);
  // up[i]: row-core pixels of seg[i] in the column ending at i (0 when i
  // itself is not row-core), capped.
  std::vector<std::uint8_t> up(n, 0);
  std::vector<int> run(w);
  for (int v = 0; v < h; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * w;
    const std::uint32_t* s = seg.data() + row;
    for (int u = 0; u < w; ++u) run[u] = (u > 0 && s[u] == s[u - 1]) ? run[u - 1] + 1 : 1;
    int right = 0;
    for (int u = w - 1; u >= 0; --u) {
      right = (u + 1 < w && s[u] == s[u + 1]) ? right + 1 : 1;
      const bool row_core = s[u] != 0 && run[u] > r && right > r;
      const std::size_t i = row + u;
      const int above = (v > 0 && up[i - w] != 0 && seg[i - w] == s[u]) ? up[i - w] : 0;
      up[i] = row_core ? static_cast<std::uint8_t>(std::min(above + 1, cap)) : 0;
    }
  }
  std::vector<std::uint32_t> core(num + 1, 0);
  std::vector<std::uint8_t> down(w, 0);  // the same count from below
  for (int v = h - 1; v >= 0; --v) {
    const std::size_t row = static_cast<std::size_t>(v) * w;
    for (int u = 0; u < w; ++u) {
      const std::size_t i = row + u;
      if (up[i] == 0) {
        down[u] = 0;
        continue;
      }
      const bool same_below = v + 1 < h && down[u] != 0 && seg[i + w] == seg[i];
      down[u] = static_cast<std::uint8_t>(std::min(same_below ? down[u] + 1 : 1, cap));
      if (up[i] > r && down[u] > r) ++core[seg[i]];
    }
  }
  return core;
}

struct Means {
  std::vector<Eigen::Vector3f> lab;
  std::vector<float> beta;
};

// Finishes the means from the sums the renumbering pass accumulated.
void FinishMeans(const std::vector<double>& count, Means* m) {
  for (std::size_t l = 1; l < count.size(); ++l) {
    if (count[l] > 0) m->lab[l] /= count[l], m->beta[l] /= count[l];
  }
}

// The surfel of least zeta among the 3D-adjacent, already assigned
// 8-neighbours of pending pixel i (0 if none).
std::uint32_t BestNeighbour(const Frame& frame, const PointFeatures& f,
                            const SurfelOptions& options, const Means& means,
                            const std::vector<std::uint32_t>& lab, std::size_t i) {
  const int w = frame.width, h = frame.height;
  const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
  const float z = frame.points[i].z();
  const float inv_lab = 1.0f / options.refinement.lab_scale;
  const float inv_beta = 1.0f / options.refinement.beta_scale_rad;
  // The adjacency threshold for an edge and a diagonal neighbour.
  const float t_edge = AdjacencyThresholdM(frame, options, z, 1.0f);
  const float t_diag = AdjacencyThresholdM(frame, options, z, std::numbers::sqrt2_v<float>);
  float best_zeta = std::numeric_limits<float>::infinity();
  std::uint32_t best = 0;
  for (int dv = -1; dv <= 1; ++dv) {
    for (int du = -1; du <= 1; ++du) {
      const int uu = u + du, vv = v + dv;
      if ((du == 0 && dv == 0) || uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
      const std::size_t j = static_cast<std::size_t>(vv) * w + uu;
      const std::uint32_t l = lab[j];
      if (l == 0 || l == kPending || l == best) continue;
      const float t = (du != 0 && dv != 0) ? t_diag : t_edge;
      if ((frame.points[i] - frame.points[j]).squaredNorm() > t * t) continue;
      const float zeta = ZetaSquared(f.lab[i], f.beta_rad[i], means.lab[l],
                                     means.beta[l], inv_lab, inv_beta);
      if (zeta < best_zeta || (zeta == best_zeta && l < best)) best_zeta = zeta, best = l;
    }
  }
  return best;
}

// Breadth-first from the surviving surfels, level by level: each level's
// pixels decide on labels assigned in earlier levels only, so the result
// does not depend on the scan order. Each pending pixel is examined only
// when a neighbour has just been assigned.
void GrowIntoFragments(const Frame& frame, const PointFeatures& f,
                       const SurfelOptions& options, const Means& means,
                       std::vector<std::uint32_t>* lab) {
  const int w = frame.width, h = frame.height;
  std::vector<std::uint8_t> queued(lab->size(), 0);
  std::vector<std::size_t> frontier, next;
  auto enqueue_pending_neighbours = [&](std::size_t i, std::vector<std::size_t>* out) {
    const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) {
        const int uu = u + du, vv = v + dv;
        if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
        const std::size_t j = static_cast<std::size_t>(vv) * w + uu;
        if ((*lab)[j] == kPending && !queued[j]) queued[j] = 1, out->push_back(j);
      }
    }
  };
  for (std::size_t i = 0; i < lab->size(); ++i) {
    if ((*lab)[i] != kPending) continue;
    const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
    bool seeded = false;
    for (int dv = -1; dv <= 1 && !seeded; ++dv) {
      for (int du = -1; du <= 1 && !seeded; ++du) {
        const int uu = u + du, vv = v + dv;
        if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
        const std::uint32_t l = (*lab)[static_cast<std::size_t>(vv) * w + uu];
        seeded = l != 0 && l != kPending;
      }
    }
    if (seeded) queued[i] = 1, frontier.push_back(i);
  }
  std::vector<std::pair<std::size_t, std::uint32_t>> assigned;
  while (!frontier.empty()) {
    assigned.clear();
    for (const std::size_t i : frontier) {
      const std::uint32_t best = BestNeighbour(frame, f, options, means, *lab, i);
      if (best != 0) assigned.emplace_back(i, best);
      queued[i] = 0;  // may be reached again through a later neighbour
    }
    for (const auto& [i, l] : assigned) (*lab)[i] = l;
    next.clear();
    for (const auto& [i, l] : assigned) enqueue_pending_neighbours(i, &next);
    frontier.swap(next);
  }
}

}  // namespace

float AdjacencyThresholdM(const Frame& frame, const SurfelOptions& options,
                          float z_m, float d_px) {
  return std::max(options.refinement.adjacency_m,
                  LocalSpacingM(z_m, d_px, frame.intrinsics.fx_px,
                                options.comparator.depth_step_per_m2));
}

Status AbsorbFragments(const Frame& frame, const PointFeatures& features,
                       const SurfelOptions& options,
                       const std::vector<std::uint32_t>& segments,
                       std::uint32_t num_segments, LabelImage* surfels) {
  const int w = frame.width, h = frame.height;
  const std::vector<std::uint32_t> core = CountCorePixels(w, h, segments, num_segments, options.sigma_px / 2);
  // Surviving segments are renumbered 1..K in raster order of appearance.
  std::vector<std::uint32_t> remap(num_segments + 1, 0);
  std::uint32_t k = 0;
  std::vector<std::uint32_t> lab(segments.size(), 0);
  // The survivors' Lab and beta sums (raster order), for zeta's means.
  Means means{std::vector<Eigen::Vector3f>(1, Eigen::Vector3f::Zero()),
              std::vector<float>(1, 0.0f)};
  std::vector<double> count(1, 0.0);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::uint32_t s = segments[i];
    if (s == 0) continue;
    if (core[s] < static_cast<std::uint32_t>(options.min_surfel_core_px)) {
      lab[i] = kPending;
      continue;
    }
    if (remap[s] == 0) {
      remap[s] = ++k;
      means.lab.emplace_back(Eigen::Vector3f::Zero());
      means.beta.push_back(0.0f);
      count.push_back(0.0);
    }
    const std::uint32_t l = remap[s];
    lab[i] = l;
    means.lab[l] += features.lab[i];
    means.beta[l] += features.beta_rad[i];
    count[l] += 1.0;
  }
  if (k == 0) {
    return FailedPreconditionError(
        "surfels: frame '" + frame.id + "' has no segment with at least " +
        std::to_string(options.min_surfel_core_px) + " core pixels");
  }
  if (k > std::numeric_limits<Label>::max()) {
    return FailedPreconditionError("surfels: frame '" + frame.id + "' gives " +
                                   std::to_string(k) +
                                   " surfels, more than a label image holds");
  }
  FinishMeans(count, &means);
  GrowIntoFragments(frame, features, options, means, &lab);
  *surfels = LabelImage(w, h);
  for (std::size_t i = 0; i < lab.size(); ++i) {
    (*surfels)[i] = lab[i] == kPending ? kUnlabeled : static_cast<Label>(lab[i]);
  }
  return Status::Ok();
}

}  // namespace sg
