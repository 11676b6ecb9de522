#include "algorithms/surfels/ceres_refiner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "algorithms/surfels/boundary_candidates.h"
#include "algorithms/surfels/fragments.h"

namespace sg {
namespace {

constexpr std::size_t kMaxDiagnostics = 64;

struct SurfelState {
  std::size_t count = 0;
  Eigen::Vector3d sum_lab = Eigen::Vector3d::Zero();
  double sum_beta = 0.0;
  Eigen::Vector3f mean_lab = Eigen::Vector3f::Zero();  // fixed within a round
  float mean_beta = 0.0f;
  std::unique_ptr<SurfaceFitter> fitter;  // built at the first fit
  std::vector<std::uint32_t> sample;      // pixel of each fit slot
  SurfaceModel model;
  bool frozen = false;  // no usable surface: no point leaves or joins it
  bool dirty = true;    // to be (re)fit
  std::size_t changed = 0;  // points moved in or out since the last fit
  double mean_cost = 0.0;   // mean E_k over the sample at the last fit
  double cost = 0.0;        // n_k * mean_cost
};

// The state of one Refine() call: surfels, their models and the labels.
class Refinement {
 public:
  Refinement(const RefinementInput& in, LabelImage* labels, RefinementSummary* summary)
      : in_(in), opt_(in.options->refinement.ceres), labels_(*labels), summary_(*summary),
        surfels_(static_cast<std::size_t>(labels->MaxLabel()) + 1),
        queued_(labels->size(), 0), near_(labels->size(), 0), refit_(surfels_.size(), 0),
        row_count_(surfels_.size() * labels->height(), 0), search_(*in.frame, *in.options) {
    const PointFeatures& f = *in.features;
    for (std::size_t i = 0; i < labels_.size(); ++i) {
      const Label k = labels_[i];
      if (k == kUnlabeled) continue;
      SurfelState& s = surfels_[k];
      ++s.count;
      s.sum_lab += f.lab[i].cast<double>();
      s.sum_beta += f.beta_rad[i];
      ++row_count_[k * static_cast<std::size_t>(labels_.height()) + i / labels_.width()];
    }
    inv_lab_ = 1.0f / in.options->refinement.lab_scale;
    inv_beta_ = 1.0f / in.options->refinement.beta_scale_rad;
  }

  void UpdateMeans() {
    for (SurfelState& s : surfels_) {
      if (s.count == 0) continue;
      s.mean_lab = (s.sum_lab / static_cast<double>(s.count)).cast<float>();
      s.mean_beta = static_cast<float>(s.sum_beta / static_cast<double>(s.count));
    }
  }

  void FitDirty(int round);
  // boundary: the boundary points the round started from.
  std::size_t Reassign(std::size_t* examined, std::size_t* boundary);

  double TotalCost() const {
    double e = 0.0;
    for (const SurfelState& s : surfels_) e += s.cost;
    return e;
  }

  std::vector<SurfaceModel> Models() const {
    std::vector<SurfaceModel> m;
    for (const SurfelState& s : surfels_) m.push_back(s.model);
    return m;
  }

 private:
  // rho(zeta^2) of point i for surfel s (Eq. 8 term of E_k).
  float ColourCost(std::size_t i, const SurfelState& s) const {
    const PointFeatures& f = *in_.features;
    return RobustRho(opt_.loss, ZetaSquared(f.lab[i], f.beta_rad[i], s.mean_lab, s.mean_beta,
                                            inv_lab_, inv_beta_));
  }
  float PointCost(std::size_t i, Label k) const {
    const SurfelState& s = surfels_[k];
    const Eigen::Vector3f& p = in_.frame->points[i];
    return GeometricCost(s.model, p, in_.normals->normals[i], InverseDistanceScale(opt_, p.z()),
                         opt_) +
           opt_.colour_weight * ColourCost(i, s);
  }
  void CollectBoundary(const std::vector<std::uint8_t>& live_label);
  void Seed(std::vector<std::pair<std::uint32_t, int>>* queue);
  Label BestCandidate(std::size_t i, Label own, const Label* cand, int n) const;
  void Diagnose(int round, Label k, const std::string& what);
  void GatherSamples();
  void Move(std::size_t i, Label to) {
    const PointFeatures& f = *in_.features;
    for (const auto& [k, sign] : {std::pair{labels_[i], -1.0}, std::pair{to, 1.0}}) {
      SurfelState& s = surfels_[k];
      if (sign > 0) ++s.count;
      else --s.count;
      s.sum_lab += sign * f.lab[i].cast<double>();
      s.sum_beta += sign * f.beta_rad[i];
      ++s.changed;
    }
    const std::size_t v = i / static_cast<std::size_t>(labels_.width());
    --row_count_[labels_[i] * static_cast<std::size_t>(labels_.height()) + v];
    ++row_count_[to * static_cast<std::size_t>(labels_.height()) + v];
    labels_[i] = to;
  }

  const RefinementInput& in_;
  const CeresRefinementOptions& opt_;
  LabelImage& labels_;
  RefinementSummary& summary_;
  std::vector<SurfelState> surfels_;
  std::vector<std::uint8_t> queued_;  // per pixel; all 0 between passes
  std::vector<std::uint8_t> near_;    // per pixel; all 0 between passes
  std::vector<std::uint8_t> refit_;   // per surfel: refit after the last sweep
  std::vector<std::uint32_t> boundary_, moved_;  // of the last sweep
  std::vector<std::uint32_t> row_count_;  // [k * height + v]: points of k in row v
  bool have_boundary_ = false, restrict_seeds_ = false;
  BoundaryCandidates search_;
  float inv_lab_ = 1.0f, inv_beta_ = 1.0f;
  std::size_t suppressed_diagnostics_ = 0;
};

void Refinement::Diagnose(int round, Label k, const std::string& what) {
  if (summary_.diagnostics.size() + 1 >= kMaxDiagnostics) {
    if (summary_.diagnostics.size() + 1 == kMaxDiagnostics) summary_.diagnostics.emplace_back();
    char line[96];
    std::snprintf(line, sizeof(line), "... and %zu more failed fits", ++suppressed_diagnostics_);
    summary_.diagnostics.back() = line;
    return;
  }
  char line[192];
  std::snprintf(line, sizeof(line), "round %d: surfel %u (%zu points): %s", round,
                static_cast<unsigned>(k), surfels_[k].count, what.c_str());
  summary_.diagnostics.push_back(line);
}

// Stride samples of the dirty surfels in raster order: slot j of a surfel
// with n points and m slots takes its floor((j + 1/2) n / m)-th point (points
// repeat when the surfel shrank below m).
void Refinement::GatherSamples() {
  std::vector<std::size_t> seen(surfels_.size(), 0), slot(surfels_.size(), 0);
  // need[k]: surfel k is sampled in this pass (label 0 never is); a byte
  // table keeps the per-pixel test of the raster pass to one load.
  std::vector<std::uint8_t> need(surfels_.size(), 0);
  bool any = false;
  for (std::size_t k = 1; k < surfels_.size(); ++k) {
    const SurfelState& s = surfels_[k];
    need[k] = s.dirty && !s.frozen && s.fitter;
    any |= need[k] != 0;
  }
  if (!any) return;
  // next[k]: raster position (within surfel k) of its next slot's point.
  auto target = [&](std::size_t k) {
    const SurfelState& s = surfels_[k];
    const std::size_t m = s.sample.size();
    return slot[k] < m ? (2 * slot[k] + 1) * s.count / (2 * m) : s.count;
  };
  std::vector<std::size_t> next(surfels_.size(), 0);
  for (std::size_t k = 1; k < surfels_.size(); ++k) {
    if (need[k]) next[k] = target(k);
  }
  std::vector<Label> sampled;
  for (std::size_t k = 1; k < surfels_.size(); ++k) {
    if (need[k]) sampled.push_back(static_cast<Label>(k));
  }
  const int w = labels_.width(), h = labels_.height();
  const Label* labels = labels_.data().data();
  for (int v = 0; v < h; ++v) {
    // A row holding no slot's point only advances the counts (row_count_).
    bool hit = false;
    for (const Label k : sampled) hit |= seen[k] + row_count_[k * h + v] > next[k];
    if (!hit) {
      for (const Label k : sampled) seen[k] += row_count_[k * h + v];
      continue;
    }
    for (std::size_t i = static_cast<std::size_t>(v) * w, end = i + w; i < end; ++i) {
      const Label k = labels[i];
      if (!need[k]) continue;
      if (seen[k]++ != next[k]) continue;
      SurfelState& s = surfels_[k];
      do {
        s.sample[slot[k]++] = static_cast<std::uint32_t>(i);
        next[k] = target(k);
      } while (next[k] == seen[k] - 1);
    }
  }
}

void Refinement::FitDirty(int round) {
  std::fill(refit_.begin(), refit_.end(), 0);
  for (std::size_t k = 1; k < surfels_.size(); ++k) {
    SurfelState& s = surfels_[k];
    if (s.frozen) continue;
    // Refit after a change of at least refit_min_changed_fraction; a
    // smaller change keeps the surface (and the mean cost) for now.
    if (s.model.kind != SurfaceKind::kNone && s.changed > 0 &&
        static_cast<double>(s.changed) >=
            opt_.refit_min_changed_fraction * static_cast<double>(s.count)) {
      s.dirty = true;
    }
    s.cost = s.mean_cost * static_cast<double>(s.count);
    if (!s.dirty) continue;
    if (s.count < static_cast<std::size_t>(opt_.min_fit_points)) {
      if (s.count > 0) Diagnose(round, static_cast<Label>(k), "too few points to fit, frozen");
      s.frozen = true;
      s.cost = s.mean_cost = 0.0;
      continue;
    }
    if (!s.fitter) {
      const int m = static_cast<int>(std::min<std::size_t>(opt_.max_fit_points, s.count));
      s.fitter = std::make_unique<SurfaceFitter>(opt_, m);
      s.sample.assign(m, 0);
    }
  }
  GatherSamples();
  for (std::size_t k = 1; k < surfels_.size(); ++k) {
    SurfelState& s = surfels_[k];
    if (!s.dirty || s.frozen) continue;
    std::vector<FitPoint>& points = s.fitter->points();
    for (std::size_t j = 0; j < s.sample.size(); ++j) {
      const std::size_t i = s.sample[j];
      const Eigen::Vector3f& p = in_.frame->points[i];
      points[j] = {p.cast<double>(), in_.normals->normals[i].cast<double>(),
                   InverseDistanceScale(opt_, p.z())};
    }
    const bool first = s.model.kind == SurfaceKind::kNone;
    const FitReport rep = s.fitter->Fit(&s.model);
    char what[128];
    if (rep.outcome == FitOutcome::kFailed) {
      std::snprintf(what, sizeof(what), "%s fitting the %s, %s",
                    FitOutcomeName(rep.outcome), first ? "plane" : "surface",
                    first ? "frozen" : "previous surface kept");
      Diagnose(round, static_cast<Label>(k), what);
      if (first) s.frozen = true;
    } else if (rep.outcome == FitOutcome::kNoConvergence) {
      std::snprintf(what, sizeof(what), "no convergence after %d solver iterations (%s kept)",
                    rep.solver_iterations, SurfaceKindName(rep.kind));
      Diagnose(round, static_cast<Label>(k), what);
    }
    s.dirty = false;
    s.changed = 0;
    refit_[k] = 1;
    double sum = 0.0;
    if (!s.frozen) {
      for (const std::uint32_t i : s.sample) sum += PointCost(i, static_cast<Label>(k));
    }
    s.mean_cost = sum / static_cast<double>(s.sample.size());
    s.cost = s.mean_cost * static_cast<double>(s.count);
  }
}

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
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        if (is_boundary(i, u, v)) boundary_.push_back(static_cast<std::uint32_t>(i));
      }
    }
    have_boundary_ = true;
    return;
  }
  std::vector<std::uint32_t> pool;
  auto add = [&](std::uint32_t i) {
    if (!queued_[i]) queued_[i] = 1, pool.push_back(i);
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
  std::sort(pool.begin(), pool.end());
  boundary_.clear();
  for (const std::uint32_t i : pool) {
    queued_[i] = 0;
    if (is_boundary(i, static_cast<int>(i % w), static_cast<int>(i / w))) boundary_.push_back(i);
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
    for (const std::uint32_t i : moved_) {  // near_: within r of a move
      const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
      for (int vv = std::max(0, v - r); vv <= std::min(h - 1, v + r); ++vv)
        for (int uu = std::max(0, u - r); uu <= std::min(w - 1, u + r); ++uu)
          near_[static_cast<std::size_t>(vv) * w + uu] = 1;
    }
    for (const std::uint32_t i : boundary_) {
      bool seed = near_[i] != 0;
      const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
      for (int vv = std::max(0, v - r); vv <= std::min(h - 1, v + r) && !seed; ++vv)
        for (int uu = std::max(0, u - r); uu <= std::min(w - 1, u + r) && !seed; ++uu)
          seed = refit_[labels_.at(uu, vv)] != 0;
      if (seed) queue->emplace_back(i, 0);
    }
    for (const std::uint32_t i : moved_) {
      const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
      for (int vv = std::max(0, v - r); vv <= std::min(h - 1, v + r); ++vv)
        for (int uu = std::max(0, u - r); uu <= std::min(w - 1, u + r); ++uu)
          near_[static_cast<std::size_t>(vv) * w + uu] = 0;
    }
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
    const float e = RobustRho(opt_.loss, geo) + opt_.colour_weight * ColourCost(i, s);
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

double Ms(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

Status CeresRefiner::Refine(const RefinementInput& in, LabelImage* labels,
                            RefinementSummary* summary, const RefinementObserver& observer) {
  SG_RETURN_IF_ERROR(CheckRefinementInput(in, *labels));
  const CeresRefinementOptions& opt = in.options->refinement.ceres;
  *summary = RefinementSummary{};
  summary->refiner = name();
  Refinement r(in, labels, summary);
  r.UpdateMeans();
  r.FitDirty(0);
  double cost = r.TotalCost();
  summary->initial_cost = cost;
  summary->termination = opt.max_rounds == 0 ? "max_rounds is 0" : "reached max_rounds";
  for (int t = 1; t <= opt.max_rounds; ++t) {
    const auto start = std::chrono::steady_clock::now();
    RefinementIteration it;
    it.iteration = t;
    std::size_t boundary = 0;
    it.moved_points = r.Reassign(&it.boundary_points, &boundary);
    r.UpdateMeans();
    r.FitDirty(t);
    it.cost = r.TotalCost();
    it.delta = it.cost - cost;
    it.accepted = it.moved_points > 0;
    it.labels = labels;
    it.ms = Ms(start);
    summary->iterations = t;
    summary->accepted += it.accepted ? 1 : 0;
    summary->cost_history.push_back(it.cost);
    summary->iteration_ms.push_back(it.ms);
    const bool keep_going = !observer || observer(it);
    const double previous = cost;
    cost = it.cost;
    const char* stop = nullptr;
    if (it.moved_points == 0) stop = "no boundary point changes its surfel";
    else if (static_cast<double>(it.moved_points) <
             opt.min_moved_fraction * static_cast<double>(boundary)) {
      stop = "fewer than min_moved_fraction of the boundary points moved";
    } else if (std::fabs(it.delta) < opt.epsilon * std::fabs(previous)) stop = "|dE| below epsilon * E";
    else if (!keep_going) stop = "stopped by the observer";
    if (stop) {
      summary->termination = stop;
      break;
    }
  }
  summary->final_cost = cost;
  models_ = r.Models();
  return Status::Ok();
}

}  // namespace sg
