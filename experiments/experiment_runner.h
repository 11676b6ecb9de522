// `surfelgrasp experiment CONFIG --out DIR`: runs every (run, frame) work
// item of an experiment plan (this shard's slice) on `jobs` threads,
// writes each frame's files and result.json as it finishes, then
// recomputes the derived files (RESULTS_FORMAT.md).
//
// Resumable: items whose result.json exists are skipped. Interruptible:
// RequestExperimentStop() (the CLI's SIGINT/SIGTERM handler) makes workers
// start no new item; items in flight finish and the derived files are
// written. Per-frame results do not depend on `jobs` or on the order in
// which items run (methods are stateless; randomness is seeded).
#pragma once

#include <cstddef>
#include <ostream>
#include <string>

#include "algorithms/core/status.h"
#include "experiments/experiment_config.h"
#include "experiments/experiment_plan.h"
#include "experiments/progress.h"

namespace sg::experiments {

struct ExperimentRunOptions {
  std::string config_path;  // recorded in experiment.json
  std::string out_dir;
  int jobs = 1;  // >= 1
  int shard_index = 0;
  int shard_count = 1;
  std::string data_root;  // --data-root
  int max_frames = 0;     // --max-frames; 0 = the config's
  bool skip_unavailable = false;
  ProgressStyle progress = ProgressStyle::kAuto;
};

struct ExperimentRunSummary {
  std::size_t items = 0;         // work items of this shard
  std::size_t skipped = 0;       // already finished before this invocation
  std::size_t ran = 0;           // finished now
  std::size_t failed = 0;        // of those, failed frames
  std::size_t write_errors = 0;  // items whose result could not be written
  bool interrupted = false;
  double wall_ms = 0.0;
};

// Plans, runs and finalizes. Log lines (warnings, progress) go to `log`;
// the progress bar to stderr. Fails on config / plan errors (before any
// frame runs), an unusable --out, or when results cannot be written; a
// failing frame is recorded and does not fail the run.
Status RunExperiment(const ExperimentConfig& config,
                     const ExperimentRunOptions& options, std::ostream& log,
                     ExperimentRunSummary* summary);

// Async-signal-safe: asks a running RunExperiment to stop after the items
// in flight.
void RequestExperimentStop();
// Clears the request (for a new run in the same process, e.g. tests).
void ResetExperimentStop();

}  // namespace sg::experiments
