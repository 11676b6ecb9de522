// Surfel stage (Sec. 3.1), stage by stage, on the frames of bench_frames.h.
// Goals (issue 5, 640x480, one thread): BM_FrontEnd (normals + features +
// two-pass labelling) <= 10 ms, BM_AnnealingIteration <= 4 ms.
//   BM_Normals, BM_Features, BM_TwoPass, BM_Fragments: one stage each, from
//     the previous stages' outputs;
//   BM_FrontEnd: normals + features + two-pass (the last two fused, as the
//     segmenter runs them: ComputeFeaturesAndTwoPass);
//   BM_InitialSegmentation: the whole initial partition S (no refinement);
//   BM_AnnealingIteration: one iteration of the annealing refiner from S
//     (manual time = the refiner's own per-iteration clock, so the O(N)
//     objective build before the first iteration is not counted; that is
//     BM_ObjectiveBuild).
//   BM_CeresRefine: the whole Ceres refinement of S (initial fits + all
//     rounds, default options; goal <= 15 ms per 640x480 frame).
#include <benchmark/benchmark.h>

#include "algorithms/surfels/fragments.h"
#include "algorithms/surfels/surfel_objective.h"
#include "algorithms/surfels/surfel_segmenter.h"
#include "algorithms/surfels/two_pass_labeling.h"
#include "tests/benchmarks/bench_frames.h"

namespace sg {
namespace {

struct Prepared {
  const Frame* frame = nullptr;
  SurfelOptions options;
  SurfelStageOutput out;
  std::vector<std::uint32_t> segments;
};

// The frame of the benchmark's argument with every surfel stage run once,
// so each benchmark starts from its own inputs. False (skipped) when the
// frame is absent or a stage fails.
bool Prepare(benchmark::State& state, Prepared* p) {
  p->frame = bench::GetFrame(state, static_cast<int>(state.range(0)));
  if (p->frame == nullptr) return false;
  Status s = SegmentSurfels(*p->frame, p->options, &p->out);
  std::uint32_t n = 0;
  if (s.ok()) {
    s = TwoPassLabeling(*p->frame, p->out.features, p->options.comparator, &p->segments, &n);
  }
  if (!s.ok()) {
    state.SkipWithError(s.ToString().c_str());
    return false;
  }
  state.counters["two_pass_segments"] = p->out.two_pass_segments;
  state.counters["surfels"] = static_cast<double>(p->out.surfels.size());
  return true;
}

void BM_Normals(benchmark::State& state) {
  Prepared p;
  if (!Prepare(state, &p)) return;
  NormalImage normals;
  for (auto _ : state) {
    benchmark::DoNotOptimize(EstimateOrganizedNormals(*p.frame, p.options.normals, &normals).ok());
  }
}

void BM_Features(benchmark::State& state) {
  Prepared p;
  if (!Prepare(state, &p)) return;
  PointFeatures f;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        ComputePointFeatures(*p.frame, p.out.normals, p.options.sigma_px, &f).ok());
  }
}

void BM_TwoPass(benchmark::State& state) {
  Prepared p;
  if (!Prepare(state, &p)) return;
  std::vector<std::uint32_t> labels;
  std::uint32_t n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        TwoPassLabeling(*p.frame, p.out.features, p.options.comparator, &labels, &n).ok());
  }
}

void BM_Fragments(benchmark::State& state) {
  Prepared p;
  if (!Prepare(state, &p)) return;
  LabelImage labels;
  for (auto _ : state) {
    benchmark::DoNotOptimize(AbsorbFragments(*p.frame, p.out.features, p.options, p.segments,
                                             p.out.two_pass_segments, &labels)
                                 .ok());
  }
}

// Normals + features + two-pass: the issue-5 goal of <= 10 ms.
void BM_FrontEnd(benchmark::State& state) {
  Prepared p;
  if (!Prepare(state, &p)) return;
  NormalImage normals;
  PointFeatures f;
  std::vector<std::uint32_t> labels;
  std::uint32_t n = 0;
  for (auto _ : state) {
    Status s = EstimateOrganizedNormals(*p.frame, p.options.normals, &normals);
    // As SegmentSurfels runs them: features and two-pass fused.
    if (s.ok()) {
      s = ComputeFeaturesAndTwoPass(*p.frame, normals, p.options.sigma_px, p.options.comparator,
                                    &f, &labels, &n);
    }
    benchmark::DoNotOptimize(s.ok());
  }
}

// Normals + features + two-pass + fragments: the initial partition S.
void BM_InitialSegmentation(benchmark::State& state) {
  Prepared p;
  if (!Prepare(state, &p)) return;
  SurfelOptions options = p.options;
  options.refinement.method = RefinementMethod::kNone;
  SurfelStageOutput out;
  for (auto _ : state) benchmark::DoNotOptimize(SegmentSurfels(*p.frame, options, &out).ok());
}

void BM_ObjectiveBuild(benchmark::State& state) {
  Prepared p;
  if (!Prepare(state, &p)) return;
  for (auto _ : state) {
    SurfelObjective objective(*p.frame, p.out.normals, p.out.features, p.out.initial_labels,
                              p.options.refinement.num_bins);
    benchmark::DoNotOptimize(objective.cost());
  }
}

// One annealing iteration from S (the paper's acceptance rule).
void BM_AnnealingIteration(benchmark::State& state) {
  Prepared p;
  if (!Prepare(state, &p)) return;
  SurfelOptions options = p.options;
  options.refinement.max_iterations = 1;
  const RefinementInput input{p.frame, &p.out.normals, &p.out.features, &options};
  const auto refiner = MakeSurfelRefiner(RefinementMethod::kAnnealing);
  for (auto _ : state) {
    LabelImage labels = p.out.initial_labels;
    RefinementSummary summary;
    if (!refiner->Refine(input, &labels, &summary, {}).ok()) state.SkipWithError("refine failed");
    state.SetIterationTime(summary.iteration_ms.empty() ? 0.0 : summary.iteration_ms[0] / 1e3);
  }
  state.counters["kept_iterations_of_full_run"] =
      static_cast<double>(p.out.refinement.accepted);
}

// The whole Ceres refinement of S (initial fits + all rounds with the
// default options; goal <= 15 ms per 640x480 frame, one thread).
void BM_CeresRefine(benchmark::State& state) {
  Prepared p;
  if (!Prepare(state, &p)) return;
  SurfelOptions options = p.options;
  options.refinement.method = RefinementMethod::kCeres;
  const RefinementInput input{p.frame, &p.out.normals, &p.out.features, &options};
  const auto refiner = MakeSurfelRefiner(RefinementMethod::kCeres);
  RefinementSummary summary, first_summary;
  LabelImage first;  // the first iteration's result: every later one must equal it
  bool repeatable = true;
  for (auto _ : state) {
    LabelImage labels = p.out.initial_labels;
    if (!refiner->Refine(input, &labels, &summary, {}).ok()) state.SkipWithError("refine failed");
    benchmark::DoNotOptimize(labels.data().data());
    state.PauseTiming();
    if (first.empty()) {
      first = labels, first_summary = summary;
    } else {
      repeatable &= labels.data() == first.data() &&
                    summary.cost_history == first_summary.cost_history;
    }
    state.ResumeTiming();
  }
  if (!repeatable) state.SkipWithError("repeated refinements of one frame differ");
  state.counters["rounds"] = summary.iterations;
  state.counters["failed_fits"] = static_cast<double>(summary.diagnostics.size());
}

BENCHMARK(BM_Normals)->SG_BENCH_FRAMES;
BENCHMARK(BM_Features)->SG_BENCH_FRAMES;
BENCHMARK(BM_TwoPass)->SG_BENCH_FRAMES;
BENCHMARK(BM_Fragments)->SG_BENCH_FRAMES;
BENCHMARK(BM_FrontEnd)->SG_BENCH_FRAMES;
BENCHMARK(BM_InitialSegmentation)->SG_BENCH_FRAMES;
BENCHMARK(BM_ObjectiveBuild)->SG_BENCH_FRAMES;
BENCHMARK(BM_AnnealingIteration)->SG_BENCH_FRAMES->UseManualTime();
BENCHMARK(BM_CeresRefine)->SG_BENCH_FRAMES;

}  // namespace
}  // namespace sg
