#include "algorithms/surfels/fragments.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "algorithms/core/simd_clones.h"
#include "algorithms/surfels/run_sums.h"

namespace sg {
namespace {

constexpr std::uint32_t kPending = std::numeric_limits<std::uint32_t>::max();

// A core pixel has its whole (2r+1)^2 patch inside its segment: it is
// row-core (r equal labels on either side in its row) and so are the r
// pixels above and below it, all of its segment. Row by row, up[u] counts
// the row-core pixels of one segment in column u ending at the current row
// (capped at 2r+1); when it reaches 2r+1, the pixel r rows up is core. One
// raster pass, O(N) whatever the patch size, and only two rows of state.
std::vector<std::uint32_t> CountCorePixels(int w, int h,
                                           const std::vector<std::uint32_t>& seg,
                                           std::uint32_t num, int r) {
  const int full = 2 * r + 1;
  std::vector<std::uint32_t> core(num + 1, 0);
  std::vector<std::uint8_t> up(w, 0), row_core(w, 0);
  for (int v = 0; v < h; ++v) {
    const std::uint32_t* s = seg.data() + static_cast<std::size_t>(v) * w;
    const std::uint32_t* above = v > 0 ? s - w : nullptr;
    for (int u = 0; u < w;) {
      int end = u + 1;
      while (end < w && s[end] == s[u]) ++end;
      std::fill(row_core.begin() + u, row_core.begin() + end, 0);
      if (s[u] != 0 && end - u > 2 * r) {
        std::fill(row_core.begin() + u + r, row_core.begin() + end - r, 1);
      }
      u = end;
    }
    for (int u = 0; u < w; ++u) {
      if (!row_core[u]) {
        up[u] = 0;
        continue;
      }
      const int run = (above != nullptr && up[u] != 0 && above[u] == s[u]) ? up[u] : 0;
      up[u] = static_cast<std::uint8_t>(std::min(run + 1, full));
      if (up[u] == full) ++core[s[u]];
    }
  }
  return core;
}

// The Lab (lanes 0-2) and beta (lane 3) sums of one run, each channel
// added in pixel order as a scalar loop would (run_sums.h); `readable`: how
// many entries lab holds from the run's first pixel on.
SG_AVX2_CLONES void SumLabBeta(
    const Eigen::Vector3f* __restrict lab, const float* __restrict beta, std::size_t len,
    std::size_t readable, double out[4]) {
  Double4 sum = {};
  for (std::size_t j = 0; j < len; ++j) {
    Double4 v;
    LoadXyz(lab + j, j + 1 < readable, &v);
    v[3] = beta[j];
    sum += v;
  }
  for (int c = 0; c < 4; ++c) out[c] = sum[c];
}

struct Means {
  std::vector<Eigen::Vector3f> lab;
  std::vector<float> beta;
};

// The means from the sums the renumbering pass accumulated.
Means FinishMeans(const std::vector<Eigen::Vector3d>& sum_lab,
                  const std::vector<double>& sum_beta, const std::vector<double>& count) {
  Means m{std::vector<Eigen::Vector3f>(count.size(), Eigen::Vector3f::Zero()),
          std::vector<float>(count.size(), 0.0f)};
  for (std::size_t l = 1; l < count.size(); ++l) {
    if (count[l] > 0) {
      m.lab[l] = (sum_lab[l] / count[l]).cast<float>();
      m.beta[l] = static_cast<float>(sum_beta[l] / count[l]);
    }
  }
  return m;
}

// The 8-neighbourhood of pixel i = v * w + u: offsets in raster order
// (dv, then du, as the scans below have always visited them), and whether
// each neighbour is inside the frame (all are for interior pixels).
struct Neighbourhood {
  std::ptrdiff_t offset[8];
  bool diagonal[8];
  explicit Neighbourhood(int w) {
    int k = 0;
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) {
        if (du == 0 && dv == 0) continue;
        offset[k] = static_cast<std::ptrdiff_t>(dv) * w + du;
        diagonal[k++] = du != 0 && dv != 0;
      }
    }
  }
  // Bit k set when neighbour k of (u, v) is inside a w x h frame.
  static unsigned InsideMask(int u, int v, int w, int h) {
    if (u > 0 && v > 0 && u + 1 < w && v + 1 < h) return 0xffu;
    unsigned mask = 0, bit = 1;
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) {
        if (du == 0 && dv == 0) continue;
        const int uu = u + du, vv = v + dv;
        if (uu >= 0 && vv >= 0 && uu < w && vv < h) mask |= bit;
        bit <<= 1;
      }
    }
    return mask;
  }
};

// The surfel of least zeta among the 3D-adjacent, already assigned
// 8-neighbours of pending pixel i (0 if none).
std::uint32_t BestNeighbour(const Frame& frame, const PointFeatures& f,
                            const SurfelOptions& options, const Means& means,
                            const Neighbourhood& nb, const std::uint32_t* lab,
                            std::size_t i) {
  const int w = frame.width, h = frame.height;
  const unsigned inside =
      Neighbourhood::InsideMask(static_cast<int>(i % w), static_cast<int>(i / w), w, h);
  const float inv_lab = 1.0f / options.refinement.lab_scale;
  const float inv_beta = 1.0f / options.refinement.beta_scale_rad;
  // The adjacency thresholds for an edge and a diagonal neighbour, computed
  // when the first candidate needs them.
  float t_edge = -1.0f, t_diag = -1.0f;
  float best_zeta = std::numeric_limits<float>::infinity();
  std::uint32_t best = 0;
  for (int k = 0; k < 8; ++k) {
    if (!(inside & (1u << k))) continue;
    const std::size_t j = i + nb.offset[k];
    const std::uint32_t l = lab[j];
    if (l == 0 || l == kPending || l == best) continue;
    if (t_edge < 0.0f) {
      const float z = frame.points[i].z();
      t_edge = AdjacencyThresholdM(frame, options, z, 1.0f);
      t_diag = AdjacencyThresholdM(frame, options, z, std::numbers::sqrt2_v<float>);
    }
    const float t = nb.diagonal[k] ? t_diag : t_edge;
    if ((frame.points[i] - frame.points[j]).squaredNorm() > t * t) continue;
    const float zeta = ZetaSquared(f.lab[i], f.beta_rad[i], means.lab[l],
                                   means.beta[l], inv_lab, inv_beta);
    if (zeta < best_zeta || (zeta == best_zeta && l < best)) best_zeta = zeta, best = l;
  }
  return best;
}

// Breadth-first from the surviving surfels, level by level: each level's
// pixels decide on labels assigned in earlier levels only, so the result
// does not depend on the scan order. Each pending pixel is examined only
// when a neighbour has just been assigned.
void GrowIntoFragments(const Frame& frame, const PointFeatures& f,
                       const SurfelOptions& options, const Means& means,
                       std::vector<std::uint32_t>* labels) {
  const int w = frame.width, h = frame.height;
  const Neighbourhood nb(w);
  std::uint32_t* lab = labels->data();
  std::vector<std::uint8_t> queued(labels->size(), 0);
  std::vector<std::uint32_t> frontier, next;
  auto enqueue_pending_neighbours = [&](std::size_t i, std::vector<std::uint32_t>* out) {
    const unsigned inside =
        Neighbourhood::InsideMask(static_cast<int>(i % w), static_cast<int>(i / w), w, h);
    for (int k = 0; k < 8; ++k) {
      if (!(inside & (1u << k))) continue;
      const std::size_t j = i + nb.offset[k];
      if (lab[j] == kPending && !queued[j]) {
        queued[j] = 1, out->push_back(static_cast<std::uint32_t>(j));
      }
    }
  };
  const std::size_t n = labels->size();
  for (std::size_t i = 0; i < n; ++i) {
    if (lab[i] != kPending) continue;
    const unsigned inside =
        Neighbourhood::InsideMask(static_cast<int>(i % w), static_cast<int>(i / w), w, h);
    bool seeded = false;
    for (int k = 0; k < 8 && !seeded; ++k) {
      if (!(inside & (1u << k))) continue;
      const std::uint32_t l = lab[i + nb.offset[k]];
      seeded = l != 0 && l != kPending;
    }
    if (seeded) queued[i] = 1, frontier.push_back(static_cast<std::uint32_t>(i));
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> assigned;
  while (!frontier.empty()) {
    assigned.clear();
    for (const std::uint32_t i : frontier) {
      const std::uint32_t best = BestNeighbour(frame, f, options, means, nb, lab, i);
      if (best != 0) assigned.emplace_back(i, best);
      queued[i] = 0;  // may be reached again through a later neighbour
    }
    for (const auto& [i, l] : assigned) lab[i] = l;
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
  // The survivors' Lab and beta sums for zeta's means, per run of equal
  // segment labels (no store-to-load chain per pixel).
  std::vector<Eigen::Vector3d> sum_lab(1, Eigen::Vector3d::Zero());
  std::vector<double> sum_beta(1, 0.0), count(1, 0.0);
  const std::size_t n = segments.size();
  for (std::size_t i = 0; i < n;) {
    const std::uint32_t s = segments[i];
    std::size_t end = i + 1;
    while (end < n && segments[end] == s) ++end;
    if (s == 0 || core[s] < static_cast<std::uint32_t>(options.min_surfel_core_px)) {
      if (s != 0) std::fill(lab.begin() + i, lab.begin() + end, kPending);
      i = end;
      continue;
    }
    if (remap[s] == 0) {
      remap[s] = ++k;
      sum_lab.emplace_back(Eigen::Vector3d::Zero());
      sum_beta.push_back(0.0);
      count.push_back(0.0);
    }
    const std::uint32_t l = remap[s];
    count[l] += static_cast<double>(end - i);
    std::fill(lab.begin() + i, lab.begin() + end, l);
    double run[4];
    SumLabBeta(features.lab.data() + i, features.beta_rad.data() + i, end - i, n - i, run);
    sum_lab[l] += Eigen::Vector3d(run[0], run[1], run[2]);
    sum_beta[l] += run[3];
    i = end;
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
  const Means means = FinishMeans(sum_lab, sum_beta, count);
  GrowIntoFragments(frame, features, options, means, &lab);
  *surfels = LabelImage(w, h);
  for (std::size_t i = 0; i < lab.size(); ++i) {
    (*surfels)[i] = lab[i] == kPending ? kUnlabeled : static_cast<Label>(lab[i]);
  }
  return Status::Ok();
}

}  // namespace sg
