// `surfelgrasp experiment CONFIG --out DIR [--jobs N] [--shard i/N] ...`
// (experiments/RESULTS_FORMAT.md): datasets x methods x sweeps over frames
// in parallel, resumable, with per-frame results and aggregates.
#include <signal.h>

#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "experiments/cli/commands.h"
#include "experiments/experiment_config.h"
#include "experiments/experiment_runner.h"

namespace sg::cli {
namespace {

struct ExperimentArgs {
  std::string config;
  experiments::ExperimentRunOptions run;
  std::string shard = "0/1";
  bool no_progress = false;
};

constexpr const char* kFooter =
    "The config format and every output file are described in "
    "experiments/RESULTS_FORMAT.md. A rerun with the same --out skips "
    "finished frames; Ctrl-C (SIGINT) or SIGTERM starts no new frame, "
    "finishes those in flight, writes the tables and exits 128 + the signal "
    "number (130, 143); a second signal stops at once. A dataset whose root "
    "is missing falls back to generated data of the same kind (said on "
    "stderr and in the results). Exit codes: 0 success (also when some "
    "frames failed: they are recorded), 1 failure (bad config, unknown "
    "method, unwritable --out), 2 usage error, 130 interrupted by SIGINT, "
    "143 by SIGTERM.";

// The first SIGINT / SIGTERM received (0 = none). Lock-free, so that the
// handler may set it.
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void OnExperimentSignal(int signal_number) {
  int none = 0;
  g_stop_signal.compare_exchange_strong(none, signal_number);
  experiments::RequestExperimentStop();
}

// SA_RESETHAND: the handler runs once per signal, a second Ctrl-C kills at
// once (its files are finished by a rerun). SA_RESTART: I/O in flight
// (result files, logs) is not cut short by EINTR. The handlers stay until
// the process exits, so a signal at any moment after this call gives the
// same exit code: 128 + signal, as a death by the signal would.
void InstallStopHandlers() {
  struct sigaction action {};
  action.sa_handler = OnExperimentSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int RunExperimentCommand(ExperimentArgs& a) {
  if (!experiments::ParseShard(a.shard, &a.run.shard_index,
                               &a.run.shard_count)) {
    Fail("--shard '" + a.shard + "': expected i/N with 0 <= i < N");
    return 2;
  }
  if (a.no_progress) a.run.progress = experiments::ProgressStyle::kOff;
  a.run.config_path = a.config;
  // Before any work: a signal while the config is read or the plan made
  // (dataset generation) still ends in a clean stop.
  experiments::ResetExperimentStop();
  g_stop_signal.store(0);
  InstallStopHandlers();
  experiments::ExperimentConfig config;
  Status status = experiments::ReadExperimentConfig(a.config, &config);
  if (!status.ok()) return Fail(status.ToString());
  experiments::ExperimentRunSummary s;
  status = experiments::RunExperiment(config, a.run, std::cerr, &s);
  if (!status.ok()) return Fail(status.ToString());
  std::cout << "experiment " << config.name << " (shard " << a.shard
            << "): " << s.items << " frame runs, " << s.skipped
            << " already finished, " << s.ran << " run now (" << s.failed
            << " failed) in "
            << experiments::Progress::FormatDuration(s.wall_ms / 1000)
            << "\n  results: " << a.run.out_dir
            << "\n  summary: " << a.run.out_dir << "/summary.csv\n";
  // A signal that came after the last frame still reports the stop.
  const int signal_number = g_stop_signal.load();
  if (s.interrupted || signal_number != 0) {
    std::cerr << "interrupted"
              << (signal_number == SIGTERM ? " (SIGTERM)" : " (SIGINT)")
              << ": rerun the same command to finish\n";
    return 128 + (signal_number != 0 ? signal_number : SIGINT);
  }
  return 0;
}

}  // namespace

void AddExperimentCommand(CLI::App* app, int* exit_code) {
  CLI::App* cmd = app->add_subcommand(
      "experiment",
      "Run an experiment config (datasets x methods x sweeps) over all "
      "frames in parallel; writes per-frame results, frames.csv and "
      "aggregates per run under --out (resumable).");
  cmd->footer(kFooter);
  auto a = std::make_shared<ExperimentArgs>();
  const unsigned cores = std::thread::hardware_concurrency();
  a->run.jobs = cores > 0 ? static_cast<int>(cores) : 1;
  cmd->add_option("CONFIG", a->config, "experiment YAML (experiments/configs)")
      ->required();
  cmd->add_option("--out", a->run.out_dir, "results directory (created)")
      ->required();
  cmd->add_option("--jobs", a->run.jobs, "frames run in parallel")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--shard", a->shard,
                  "run only work items k with k mod N == i (i/N, 0-based); "
                  "combine shards with `surfelgrasp merge`")
      ->capture_default_str();
  cmd->add_option("--data-root", a->run.data_root,
                  "directory holding the datasets (overrides the config's "
                  "data_root and SG_DATA_ROOT)");
  cmd->add_option("--max-frames", a->run.max_frames,
                  "at most N evenly spaced frames per dataset")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--skip-unavailable", a->run.skip_unavailable,
                "skip methods that are not registered (yet) instead of "
                "failing; they are listed in experiment.json");
  cmd->add_flag("--no-progress", a->no_progress,
                "no progress output (bar on a terminal, lines otherwise)");
  cmd->callback([a, exit_code] { *exit_code = RunExperimentCommand(*a); });
}

}  // namespace sg::cli
