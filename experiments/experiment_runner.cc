#include "experiments/experiment_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <system_error>
#include <thread>
#include <vector>

#include "experiments/experiment_outputs.h"
#include "experiments/frame_task.h"
#include "experiments/results_io.h"

namespace sg::experiments {
namespace {

namespace fs = std::filesystem;

// Lock-free, so that a signal handler may set it.
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);

Status PrepareOutDir(const ExperimentConfig& config,
                     const ExperimentRunOptions& o) {
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec || !fs::is_directory(o.out_dir)) {
    return InternalError(o.out_dir + ": cannot create the output directory" +
                         (ec ? ": " + ec.message() : std::string()));
  }
  return WriteFileAtomic((fs::path(o.out_dir) / "config.yaml").string(),
                         config.text);
}

Status WriteRunDescriptions(const ExperimentConfig& config,
                            const ExperimentPlan& plan,
                            const std::string& out_dir) {
  for (const RunPlan& run : plan.runs) {
    const fs::path dir = fs::path(out_dir) / run.dir_name;
    std::error_code ec;
    fs::create_directories(dir / "frames", ec);
    if (ec)
      return InternalError(dir.string() + ": cannot create: " + ec.message());
    SG_RETURN_IF_ERROR(WriteFileAtomic((dir / "run.json").string(),
                                       RunJson(config, plan, run)));
  }
  return Status::Ok();
}

// The items of this shard that have no result.json yet.
std::vector<WorkItem> PendingItems(const ExperimentPlan& plan,
                                   const std::vector<WorkItem>& items,
                                   const std::string& out_dir) {
  std::vector<WorkItem> pending;
  for (const WorkItem& item : items) {
    const RunPlan& run = plan.runs[item.run];
    const ResolvedDataset& d = plan.datasets[run.dataset];
    const std::string run_dir = (fs::path(out_dir) / run.dir_name).string();
    std::error_code ec;
    if (!fs::exists(FrameRecordPath(run_dir, d.reader->FrameId(item.frame)),
                    ec)) {
      pending.push_back(item);
    }
  }
  return pending;
}

struct Counters {
  std::atomic<std::size_t> ran{0}, failed{0}, write_errors{0};
  std::mutex log_mutex;
};

// One work item; a failure to write its files is counted and logged.
void RunItem(const ExperimentConfig& config, const ExperimentPlan& plan,
             const WorkItem& item, const ExperimentRunOptions& o,
             std::ostream& log, Progress* progress, Counters* counters) {
  const RunPlan& run = plan.runs[item.run];
  const std::string run_dir = (fs::path(o.out_dir) / run.dir_name).string();
  FrameRecord record;
  Status s;
  try {
    s = RunFrameTask(config, plan, item, run_dir, &record);
  } catch (const std::exception& e) {  // e.g. bad_alloc while writing
    s = InternalError(std::string("uncaught exception: ") + e.what());
  }
  if (!s.ok()) {
    ++counters->write_errors;
    std::lock_guard<std::mutex> lock(counters->log_mutex);
    log << "error: " << run.dir_name << ": " << s.ToString() << "\n";
    return;
  }
  ++counters->ran;
  if (!record.ok) ++counters->failed;
  progress->Done(run.dir_name + "/" + record.frame, record.ok, record.time_ms);
}

// `jobs` threads (the caller and jobs - 1 more) take the next item from a
// shared counter until none is left or a stop is requested. Plain threads
// rather than a TBB arena: an item is a whole frame (tens of ms to
// seconds), so work stealing buys nothing, and ThreadSanitizer
// (`./run test --tsan`) sees every synchronization of std::thread, while
// Debian's uninstrumented libtbb hides its own — TSan would flag the
// hand-over of items as races, and suppressing those would hide real races
// in the items too.
void RunItems(const ExperimentConfig& config, const ExperimentPlan& plan,
              const std::vector<WorkItem>& pending,
              const ExperimentRunOptions& o, std::ostream& log,
              Counters* counters) {
  Progress progress(pending.size(), o.progress, stderr);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    while (!g_stop.load()) {
      const std::size_t k = next.fetch_add(1);
      if (k >= pending.size()) return;
      RunItem(config, plan, pending[k], o, log, &progress, counters);
    }
  };
  const std::size_t threads =
      std::min(static_cast<std::size_t>(o.jobs), pending.size());
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {  // no more threads: fewer workers,
      break;                              // the same results
    }
  }
  work();
  for (std::thread& t : pool) t.join();
  progress.Finish();
}

}  // namespace

void RequestExperimentStop() { g_stop.store(true); }
void ResetExperimentStop() { g_stop.store(false); }

Status RunExperiment(const ExperimentConfig& config,
                     const ExperimentRunOptions& o, std::ostream& log,
                     ExperimentRunSummary* summary) {
  const auto start = std::chrono::steady_clock::now();
  if (o.jobs < 1) return InvalidArgumentError("--jobs must be at least 1");
  if (o.shard_count < 1 || o.shard_index < 0 ||
      o.shard_index >= o.shard_count) {
    return InvalidArgumentError("--shard must be i/N with 0 <= i < N");
  }
  SG_RETURN_IF_ERROR(PrepareOutDir(config, o));
  PlanOptions po;
  po.data_root = o.data_root;
  po.out_dir = o.out_dir;
  po.max_frames = o.max_frames;
  po.skip_unavailable = o.skip_unavailable;
  ExperimentPlan plan;
  SG_RETURN_IF_ERROR(MakeExperimentPlan(config, po, log, &plan));
  const std::vector<RunEntry> entries = RunEntries(plan);
  SG_RETURN_IF_ERROR(CheckResumable(o.out_dir, entries));
  SG_RETURN_IF_ERROR(WriteRunDescriptions(config, plan, o.out_dir));

  const std::vector<WorkItem> items =
      ShardWorkItems(plan, o.shard_index, o.shard_count);
  const std::vector<WorkItem> pending = PendingItems(plan, items, o.out_dir);
  ExperimentRunSummary s;
  s.items = items.size();
  s.skipped = items.size() - pending.size();
  Counters counters;
  RunItems(config, plan, pending, o, log, &counters);
  s.ran = counters.ran;
  s.failed = counters.failed;
  s.write_errors = counters.write_errors;
  s.interrupted = g_stop.load();

  ExperimentMeta meta;
  meta.config_file = o.config_path;
  meta.shard =
      std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count);
  meta.jobs = o.jobs;
  meta.interrupted = s.interrupted;
  meta.skipped_methods = plan.skipped_methods;
  meta.fallbacks = FallbackEntries(plan);
  s.wall_ms = std::chrono::duration<double, std::milli>(
                  std::chrono::steady_clock::now() - start)
                  .count();
  meta.wall_ms = s.wall_ms;
  SG_RETURN_IF_ERROR(FinalizeExperiment(o.out_dir, config, entries, meta));
  *summary = s;
  if (s.write_errors > 0) {
    return InternalError(std::to_string(s.write_errors) +
                         " frame result(s) could not be written (see above)");
  }
  return Status::Ok();
}

}  // namespace sg::experiments
