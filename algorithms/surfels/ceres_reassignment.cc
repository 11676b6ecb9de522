#include "algorithms/surfels/ceres_refinement.h"

#include <algorithm>
#include <cstring>

// The reassignment of boundary points of CeresRefiner (ceres_refiner.h):
// the boundary list, the seeds of a round, the least-cost candidate and the
// breadth-first sweep.
namespace sg::ceres_refinement {

// The boundary at the start of a round, in raster order. Round 1 scans the
// image; later rounds update the last list: a pixel can only enter or leave
// the boundary if it or a 4-neighbour moved (or its surfel froze), so the
// union of the last boundary, the moved pixels and their 4-neighbours,
// filtered and sorted, is exactly what the scan would give.
void Refinement::CollectBoundary(const std::vector<std::uint8_t>& live_label) {
  const int w = labels_.width(), h = labels_.height();
  const Label* lab = labels_.data().data();
  auto is_boundary = [&](std::size_t i, int u, int v) {
    const Label l = lab[i];
    if (!live_label[l]) return false;
    auto other = [&](Label m) { return m != kUnlabeled && m != l; };
    return (u > 0 && other(lab[i - 1])) || (u + 1 < w && other(lab[i + 1])) ||
           (v > 0 && other(lab[i - w])) || (v + 1 < h && other(lab[i + w]));
  };
  if (!have_boundary_) {
    // Interior pixels (not on the image border) need no bounds tests; the
    // border ones take is_boundary(). Same list, same raster order.
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(w), 0);
    for (int v = 0; v < h; ++v) {
      const std::size_t row = static_cast<std::size_t>(v) * w;
      if (v == 0 || v + 1 == h || w < 3) {
        for (int u = 0; u < w; ++u)
          if (is_boundary(row + u, u, v)) boundary_.push_back(static_cast<std::uint32_t>(row + u));
        continue;
      }
      if (is_boundary(row, 0, v)) boundary_.push_back(static_cast<std::uint32_t>(row));
      // The neighbour test branch-free over the inner columns (the compiler
      // vectorises it) into mask, then the live test on the few hits.
      const Label* __restrict c = lab + row;
      for (int u = 1; u + 1 < w; ++u) {
        const Label l = c[u];
        const Label a = c[u - 1], b = c[u + 1], up = c[u - w], dn = c[u + w];
        mask[u] = static_cast<std::uint8_t>(
            ((a != kUnlabeled) & (a != l)) | ((b != kUnlabeled) & (b != l)) |
            ((up != kUnlabeled) & (up != l)) | ((dn != kUnlabeled) & (dn != l)));
      }
      for (int u = 1; u + 1 < w; ++u) {
        if (mask[u] && live_label[c[u]]) boundary_.push_back(static_cast<std::uint32_t>(row + u));
      }
      const std::size_t last = row + w - 1;
      if (is_boundary(last, w - 1, v)) boundary_.push_back(static_cast<std::uint32_t>(last));
    }
    have_boundary_ = true;
    return;
  }
  // The union is marked in queued_ and read back in raster order by a scan
  // of the marks, 8 bytes at a time (the marks are sparse): the same sorted,
  // duplicate-free list as sorting it, at a fraction of the cost.
  std::size_t lo = labels_.size(), hi = 0;
  auto add = [&](std::uint32_t i) {
    queued_[i] = 1;
    lo = std::min<std::size_t>(lo, i), hi = std::max<std::size_t>(hi, i + 1);
  };
  for (const std::uint32_t i : boundary_) add(i);
  for (const std::uint32_t i : moved_) {
    const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
    add(i);
    if (u > 0) add(i - 1);
    if (u + 1 < w) add(i + 1);
    if (v > 0) add(i - w);
    if (v + 1 < h) add(i + w);
  }
  boundary_.clear();
  std::uint8_t* mark = queued_.data();
  for (std::size_t i = lo; i < hi;) {
    if (i + 8 <= hi) {
      std::uint64_t word;
      std::memcpy(&word, mark + i, sizeof(word));
      if (word == 0) {
        i += 8;
        continue;
      }
    }
    const std::size_t end = std::min(hi, i + 8);
    for (; i < end; ++i) {
      if (!mark[i]) continue;
      mark[i] = 0;
      const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
      if (is_boundary(i, u, v)) boundary_.push_back(static_cast<std::uint32_t>(i));
    }
  }
}

// The boundary points a round starts from: all of them in round 1; later,
// those that the last round could have changed the decision of: within the
// patch radius of a point it moved, or with a surfel refit after it in
// their sigma x sigma patch (paper/method_notes.md, "Ceres refinement").
void Refinement::Seed(std::vector<std::pair<std::uint32_t, int>>* queue) {
  const int w = labels_.width(), h = labels_.height(), r = in_.options->sigma_px / 2;
  if (!restrict_seeds_) {
    for (const std::uint32_t i : boundary_) queue->emplace_back(i, 0);
  } else {
    // near_ marks the moved pixels; a boundary point is a seed when its
    // sigma x sigma patch holds a moved pixel or a pixel of a refit surfel
    // (one scan of its patch; the same seeds as marking every moved pixel's
    // patch, at a third of the cost when the moves are dense).
    for (const std::uint32_t i : moved_) near_[i] = 1;
    const Label* lab = labels_.data().data();
    const std::uint8_t* moved = near_.data();
    for (const std::uint32_t i : boundary_) {
      bool seed = refit_[lab[i]] != 0;
      if (!seed) {
        const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
        const int u0 = std::max(0, u - r), u1 = std::min(w - 1, u + r);
        for (int vv = std::max(0, v - r); vv <= std::min(h - 1, v + r) && !seed; ++vv) {
          const std::size_t row = static_cast<std::size_t>(vv) * w;
          for (int uu = u0; uu <= u1; ++uu) seed |= (moved[row + uu] | refit_[lab[row + uu]]) != 0;
        }
      }
      if (seed) queue->emplace_back(i, 0);
    }
    for (const std::uint32_t i : moved_) near_[i] = 0;
  }
  for (const auto& [i, depth] : *queue) queued_[i] = 1;
}

// The candidate of least E_k among those whose surface point i fits
// (inlier_residual), or own. The same costs as PointCost(); the colour term
// is only evaluated for candidates that fit.
Label Refinement::BestCandidate(std::size_t i, Label own, const Label* cand, int n) const {
  const Eigen::Vector3f& p = in_.frame->points[i];
  const Eigen::Vector3f& np = in_.normals->normals[i];
  const float inv_sd = InverseDistanceScale(opt_, p.z());
  const float inlier2 = opt_.inlier_residual * opt_.inlier_residual;
  Label best = own;
  float best_cost = -1.0f;  // PointCost(i, own), once a candidate fits
  for (int c = 1; c < n; ++c) {
    const SurfelState& s = surfels_[cand[c]];
    const float geo = ScaledSquaredResidual(s.model, p, np, inv_sd, opt_);
    if (!(geo <= inlier2)) continue;
    if (best_cost < 0.0f) best_cost = PointCost(i, own);
    // The colour term is >= 0 (colour_weight >= 0): a candidate whose
    // geometric term alone reaches the best cost cannot win.
    const float g = RobustRho(opt_.loss, geo);
    if (!(g < best_cost)) continue;
    const float e = g + opt_.colour_weight * ColourCost(i, s);
    if (e < best_cost) best_cost = e, best = cand[c];
  }
  return best;
}

// One breadth-first sweep from the seeds (header). Returns moved points.
std::size_t Refinement::Reassign(std::size_t* examined, std::size_t* boundary) {
  const int w = labels_.width(), h = labels_.height();
  // live[l]: label l is a surfel that may lose or gain points (not 0, not
  // frozen); a byte table keeps the passes cheap.
  std::vector<std::uint8_t> live_label(surfels_.size(), 0), frozen(surfels_.size(), 0);
  for (std::size_t k = 1; k < surfels_.size(); ++k) {
    frozen[k] = surfels_[k].frozen;
    live_label[k] = !frozen[k];
  }
  CollectBoundary(live_label);
  *boundary = boundary_.size();
  std::vector<std::pair<std::uint32_t, int>> queue;
  Seed(&queue);
  moved_.clear();
  *examined = 0;
  Label cand[BoundaryCandidates::kMaxCandidates];
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const auto [i, depth] = queue[head];
    queued_[i] = 0;
    const Label own = labels_[i];
    if (surfels_[own].frozen) continue;
    const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
    const int n = search_.Find(labels_, u, v, own, frozen.data(), cand);
    if (n == 1) continue;
    ++*examined;
    const Label best = BestCandidate(i, own, cand, n);
    if (best == own) continue;
    Move(i, best);
    moved_.push_back(i);
    if (depth + 1 >= opt_.max_shift_px) continue;
    const int nu[4] = {u - 1, u + 1, u, u}, nv[4] = {v, v, v - 1, v + 1};
    for (int k = 0; k < 4; ++k) {
      if (nu[k] < 0 || nu[k] >= w || nv[k] < 0 || nv[k] >= h) continue;
      const std::size_t j = labels_.Index(nu[k], nv[k]);
      if (!live_label[labels_[j]] || queued_[j] || labels_[j] == best) continue;
      queued_[j] = 1;
      queue.emplace_back(static_cast<std::uint32_t>(j), depth + 1);
    }
  }
  restrict_seeds_ = opt_.restrict_later_rounds;
  return moved_.size();
}

}  // namespace sg::ceres_refinement
