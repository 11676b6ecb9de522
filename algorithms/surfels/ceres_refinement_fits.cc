#include "algorithms/surfels/ceres_refinement.h"

#include <algorithm>
#include <cstdio>

// The surface fits of CeresRefiner (ceres_refiner.h): per-surfel running
// sums, the stride samples and the (re)fits with their diagnostics.
namespace sg::ceres_refinement {

Refinement::Refinement(const RefinementInput& in, LabelImage* labels, RefinementSummary* summary)
    : in_(in), opt_(in.options->refinement.ceres), labels_(*labels), summary_(*summary),
      surfels_(static_cast<std::size_t>(labels->MaxLabel()) + 1),
      queued_(labels->size(), 0), near_(labels->size(), 0), refit_(surfels_.size(), 0),
      row_count_(surfels_.size() * labels->height(), 0), search_(*in.frame, *in.options) {
  const PointFeatures& f = *in.features;
  const std::size_t w = static_cast<std::size_t>(labels_.width());
  const std::size_t h = static_cast<std::size_t>(labels_.height());
  const Label* lab = labels_.data().data();
  // Row by row (the row index without a division per pixel); the sums in
  // raster order as before, so the means are bit-identical.
  for (std::size_t v = 0, i = 0; v < h; ++v) {
    for (const std::size_t end = i + w; i < end; ++i) {
      const Label k = lab[i];
      if (k == kUnlabeled) continue;
      SurfelState& s = surfels_[k];
      ++s.count;
      s.sum_lab += f.lab[i].cast<double>();
      s.sum_beta += f.beta_rad[i];
      ++row_count_[k * h + v];
    }
  }
  inv_lab_ = 1.0f / in.options->refinement.lab_scale;
  inv_beta_ = 1.0f / in.options->refinement.beta_scale_rad;
}

void Refinement::UpdateMeans() {
  for (SurfelState& s : surfels_) {
    if (s.count == 0) continue;
    s.mean_lab = (s.sum_lab / static_cast<double>(s.count)).cast<float>();
    s.mean_beta = static_cast<float>(s.sum_beta / static_cast<double>(s.count));
  }
}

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
// repeat when the surfel shrank below m). The per-row counts (row_count_)
// locate the row of each slot's point; only that row is scanned, for that
// surfel's label (until session 6 every row holding any slot was scanned
// for every surfel: same samples, ~5x the work).
void Refinement::GatherSamples() {
  const std::size_t w = static_cast<std::size_t>(labels_.width());
  const std::size_t h = static_cast<std::size_t>(labels_.height());
  const Label* labels = labels_.data().data();
  for (std::size_t k = 1; k < surfels_.size(); ++k) {
    SurfelState& s = surfels_[k];
    if (!s.dirty || s.frozen || !s.fitter) continue;
    const std::size_t m = s.sample.size();
    const std::uint32_t* rows = &row_count_[k * h];
    std::size_t v = 0, before = 0;  // row of the slot; points of k in rows < v
    std::size_t row = h, pos = 0, rank = 0;  // scan cursor: row, pixel, rank there
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t t = (2 * j + 1) * s.count / (2 * m);
      while (before + rows[v] <= t) before += rows[v++];
      if (row != v) row = v, pos = v * w, rank = 0;
      const std::size_t r = t - before;  // rank of the point within row v
      for (;; ++pos) {
        if (labels[pos] != k) continue;
        if (rank == r) break;
        ++rank;
      }
      s.sample[j] = static_cast<std::uint32_t>(pos);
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

}  // namespace sg::ceres_refinement
