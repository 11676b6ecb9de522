// The per-frame axial noise estimate (EstimateDepthNoise, the
// normals.estimate_axial_noise option) on the frames of bench_frames.h.
// Goal: < 0.5 ms per 640x480 frame (one thread), against ~8-10 ms for the
// front end it feeds; it runs only with the noise-adaptive window on.
#include <benchmark/benchmark.h>

#include "algorithms/normals/depth_noise_estimate.h"
#include "tests/benchmarks/bench_frames.h"

namespace sg {
namespace {

void BM_DepthNoiseEstimate(benchmark::State& state) {
  const Frame* frame = bench::GetFrame(state, static_cast<int>(state.range(0)));
  if (frame == nullptr) return;
  DepthNoiseEstimate e;
  for (auto _ : state) {
    benchmark::DoNotOptimize(EstimateDepthNoise(*frame, {}, &e).ok());
  }
  state.counters["c_per_m_x1e6"] = e.axial_noise_per_m * 1e6;
  state.counters["samples"] = static_cast<double>(e.samples);
}

BENCHMARK(BM_DepthNoiseEstimate)->SG_BENCH_FRAMES;

}  // namespace
}  // namespace sg
