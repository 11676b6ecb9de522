// main() of surfelgrasp_benchmark: Google Benchmark's, plus the one-time
// warm-up (bench_frames.h), the CLI's heap setting (KeepFreedMemoryForReuse,
// pipeline.h) and the machine's load in the JSON context, since timings on a
// loaded machine are not comparable with idle ones.
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

#include "algorithms/pipeline.h"
#include "tests/benchmarks/bench_frames.h"

int main(int argc, char** argv) {
  // As the CLI does: per-frame buffers are reused, not re-faulted.
  sg::KeepFreedMemoryForReuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::ifstream loadavg("/proc/loadavg");
  std::string load;
  std::getline(loadavg, load);
  benchmark::AddCustomContext("loadavg_at_start", load);
  benchmark::AddCustomContext("frames", "0-4 real 640x480 (../shared/data), "
                                        "5-7 synthetic stacked 320x240, 640x480, 1280x960");
  sg::bench::WarmUp();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
