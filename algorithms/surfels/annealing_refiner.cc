#include "algorithms/surfels/annealing_refiner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "algorithms/surfels/boundary_candidates.h"
#include "algorithms/surfels/fragments.h"
#include "algorithms/surfels/surfel_objective.h"

namespace sg {
namespace {

struct Proposal {
  std::uint32_t pixel;
  Label from, to;
};

// Uniform [0, 1) from the raw engine output, so the sequence is the same on
// every standard library (std::uniform_real_distribution is not).
double Uniform(std::mt19937_64* rng) {
  return static_cast<double>((*rng)() >> 11) * 0x1.0p-53;
}

// The label of least zeta among the 3D-adjacent surfels of the patch.
Label BestLabel(const RefinementInput& in, const SurfelObjective& objective,
                const BoundaryCandidates& search, int u, int v, Label own) {
  const std::size_t i = objective.labels().Index(u, v);
  Label cand[BoundaryCandidates::kMaxCandidates];
  const int n = search.Find(objective.labels(), u, v, own, nullptr, cand);
  if (n == 1) return own;
  const PointFeatures& f = *in.features;
  const float inv_lab = 1.0f / in.options->refinement.lab_scale;
  const float inv_beta = 1.0f / in.options->refinement.beta_scale_rad;
  Label best = own;
  float best_zeta = ZetaSquared(f.lab[i], f.beta_rad[i], objective.MeanLab(own),
                                objective.MeanBeta(own), inv_lab, inv_beta);
  for (int c = 1; c < n; ++c) {
    const float zeta = ZetaSquared(f.lab[i], f.beta_rad[i], objective.MeanLab(cand[c]),
                                   objective.MeanBeta(cand[c]), inv_lab, inv_beta);
    if (zeta < best_zeta) best_zeta = zeta, best = cand[c];
  }
  return best;
}

// mask[u] = 1 for the points of row v that are boundary points
// (IsBoundaryPixel): branch-free over the row's inner columns, so the
// compiler vectorises it; the two end columns use IsBoundaryPixel itself.
void BoundaryRow(const LabelImage& labels, int v, std::uint8_t* __restrict mask) {
  const int w = labels.width(), h = labels.height();
  const Label* __restrict row = labels.data().data() + static_cast<std::size_t>(v) * w;
  // Off-frame rows count as unlabelled, which never makes a boundary.
  const Label* __restrict above = v > 0 ? row - w : row;
  const Label* __restrict below = v + 1 < h ? row + w : row;
  for (int u = 1; u + 1 < w; ++u) {
    const Label l = row[u];
    const Label a = row[u - 1], b = row[u + 1], c = above[u], d = below[u];
    mask[u] = static_cast<std::uint8_t>(
        (l != kUnlabeled) & (((a != kUnlabeled) & (a != l)) | ((b != kUnlabeled) & (b != l)) |
                             ((c != kUnlabeled) & (c != l)) | ((d != kUnlabeled) & (d != l))));
  }
  for (const int u : {0, w - 1}) {
    const Label l = row[u];
    mask[u] = l != kUnlabeled && IsBoundaryPixel(labels, u, v, l);
  }
}

// The boundary points of `labels` in raster order (one pass over the frame).
std::vector<std::uint32_t> FindBoundary(const LabelImage& labels) {
  std::vector<std::uint32_t> boundary;
  const int w = labels.width(), h = labels.height();
  std::vector<std::uint8_t> mask(w);
  for (int v = 0; v < h; ++v) {
    BoundaryRow(labels, v, mask.data());
    const std::uint32_t row = static_cast<std::uint32_t>(v) * static_cast<std::uint32_t>(w);
    for (int u = 0; u < w; ++u) {
      if (mask[u]) boundary.push_back(row + static_cast<std::uint32_t>(u));
    }
  }
  return boundary;
}

// After moves: only the moved points and their 4-neighbours can have
// changed whether they are boundary points, so the list is updated from
// them (raster order kept, so Metropolis draws its numbers in the same
// order as a full scan would).
void UpdateBoundary(const LabelImage& labels, const std::vector<Proposal>& moves,
                    std::vector<std::uint32_t>* boundary) {
  if (moves.empty()) return;
  const int w = labels.width(), h = labels.height();
  std::vector<std::uint32_t> cand = *boundary;
  for (const Proposal& m : moves) {
    const int u = static_cast<int>(m.pixel % w), v = static_cast<int>(m.pixel / w);
    cand.push_back(m.pixel);
    if (u > 0) cand.push_back(m.pixel - 1);
    if (u + 1 < w) cand.push_back(m.pixel + 1);
    if (v > 0) cand.push_back(m.pixel - w);
    if (v + 1 < h) cand.push_back(m.pixel + w);
  }
  std::sort(cand.begin(), cand.end());
  cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
  boundary->clear();
  for (const std::uint32_t i : cand) {
    const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
    const Label l = labels[i];
    if (l != kUnlabeled && IsBoundaryPixel(labels, u, v, l)) boundary->push_back(i);
  }
}

std::vector<Proposal> Propose(const RefinementInput& in,
                              const SurfelObjective& objective,
                              const std::vector<std::uint32_t>& boundary,
                              bool random_subset, std::mt19937_64* rng,
                              std::size_t* examined) {
  const LabelImage& labels = objective.labels();
  const int w = labels.width();
  const BoundaryCandidates search(*in.frame, *in.options);
  const double fraction = in.options->refinement.proposal_fraction;
  std::vector<Proposal> proposals;
  *examined = 0;
  for (const std::uint32_t i : boundary) {
    const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
    const Label l = labels[i];
    if (random_subset && Uniform(rng) >= fraction) continue;
    ++*examined;
    const Label best = BestLabel(in, objective, search, u, v, l);
    if (best != l) proposals.push_back({i, l, best});
  }
  return proposals;
}

// Applies the proposals; with pairwise blocks, each (from, to) block is
// kept only if it raises the two surfels' terms of Eq. 7. Returns the moves
// that were applied.
std::vector<Proposal> Apply(std::vector<Proposal> proposals, bool pairwise_blocks,
                            SurfelObjective* objective) {
  if (!pairwise_blocks) {
    for (const Proposal& m : proposals) objective->Move(m.pixel, m.to);
    return proposals;
  }
  std::stable_sort(proposals.begin(), proposals.end(), [](const Proposal& a, const Proposal& b) {
    return a.from != b.from ? a.from < b.from : a.to < b.to;
  });
  std::vector<Proposal> applied;
  for (std::size_t begin = 0; begin < proposals.size();) {
    std::size_t end = begin;
    const Label from = proposals[begin].from, to = proposals[begin].to;
    while (end < proposals.size() && proposals[end].from == from && proposals[end].to == to) ++end;
    const double before = objective->SurfelTerm(from) + objective->SurfelTerm(to);
    for (std::size_t k = begin; k < end; ++k) objective->Move(proposals[k].pixel, to);
    if (objective->SurfelTerm(from) + objective->SurfelTerm(to) > before) {
      applied.insert(applied.end(), proposals.begin() + begin, proposals.begin() + end);
    } else {
      for (std::size_t k = end; k-- > begin;) objective->Move(proposals[k].pixel, from);
    }
    begin = end;
  }
  return applied;
}

// One iteration: propose S_new, apply it, judge it, undo it if rejected.
RefinementIteration RunIteration(const RefinementInput& in, int t, double temperature,
                                 std::mt19937_64* rng, std::vector<std::uint8_t>* touched_mark,
                                 std::vector<std::uint32_t>* boundary,
                                 SurfelObjective* objective) {
  const RefinementOptions& opt = in.options->refinement;
  const bool metropolis = opt.acceptance == AcceptanceRule::kMetropolis;
  const auto start = std::chrono::steady_clock::now();
  RefinementIteration it;
  it.iteration = t;
  it.temperature = metropolis ? temperature : 0.0;
  const double c_old = objective->cost();
  const std::vector<Proposal> proposals =
      Apply(Propose(in, *objective, *boundary, metropolis, rng, &it.boundary_points),
            opt.pairwise_blocks, objective);
  it.moved_points = proposals.size();
  std::vector<Label> touched;
  for (const Proposal& m : proposals) {
    for (const Label k : {m.from, m.to}) {
      if (!(*touched_mark)[k]) (*touched_mark)[k] = 1, touched.push_back(k);
    }
  }
  for (const Label k : touched) (*touched_mark)[k] = 0;
  const auto old_refs = objective->RefreshReferences(touched, opt.reference_refresh_m,
                                                     opt.reference_refresh_rad);
  objective->ResumCost();
  it.delta = objective->cost() - c_old;
  it.accepted = !proposals.empty() &&
                (it.delta > 0 || (metropolis && Uniform(rng) < std::exp(it.delta / temperature)));
  if (!it.accepted) {
    for (auto m = proposals.rbegin(); m != proposals.rend(); ++m) objective->Move(m->pixel, m->from);
    objective->RestoreReferences(old_refs);
    objective->ResumCost();
  } else {
    UpdateBoundary(objective->labels(), proposals, boundary);
  }
  it.cost = objective->cost();
  it.labels = &objective->labels();
  it.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
  return it;
}

// Why the refinement stops after `it`, or nullptr to go on.
const char* StopReason(const RefinementIteration& it, const RefinementOptions& opt,
                       bool keep_going) {
  if (it.moved_points == 0) return "no boundary point changes its surfel";
  if (it.accepted && std::fabs(it.delta) < opt.epsilon) return "|dC| below epsilon";
  if (!it.accepted && opt.acceptance == AcceptanceRule::kImprovementOnly) {
    return "C(S) did not increase";
  }
  if (!keep_going) return "stopped by the observer";
  return nullptr;
}

}  // namespace

Status AnnealingRefiner::Refine(const RefinementInput& in, LabelImage* labels,
                                RefinementSummary* summary,
                                const RefinementObserver& observer) {
  SG_RETURN_IF_ERROR(CheckRefinementInput(in, *labels));
  const RefinementOptions& opt = in.options->refinement;
  SurfelObjective objective(*in.frame, *in.normals, *in.features, *labels, opt.num_bins);
  *summary = RefinementSummary{};
  summary->refiner = name();
  summary->initial_cost = objective.cost();
  summary->termination = "reached max_iterations";
  std::mt19937_64 rng(opt.seed);
  std::vector<std::uint8_t> touched_mark(objective.num_surfels() + 1, 0);
  std::vector<std::uint32_t> boundary = FindBoundary(objective.labels());
  double temperature = opt.initial_temperature;
  for (int t = 1; t <= opt.max_iterations; ++t) {
    const RefinementIteration it =
        RunIteration(in, t, temperature, &rng, &touched_mark, &boundary, &objective);
    summary->iterations = t;
    summary->accepted += it.accepted ? 1 : 0;
    summary->cost_history.push_back(it.cost);
    summary->iteration_ms.push_back(it.ms);
    temperature *= opt.cooling;
    const bool keep_going = !observer || observer(it);
    if (const char* reason = StopReason(it, opt, keep_going)) {
      summary->termination = reason;
      break;
    }
  }
  summary->final_cost = objective.cost();
  *labels = objective.labels();
  return Status::Ok();
}

}  // namespace sg
