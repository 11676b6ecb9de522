// `surfelgrasp experiment` stopped from outside (issue #12): kill -9 at
// seeded random moments, then resumed until done, gives the same results as
// an uninterrupted run, and at no moment is a visible file half-written;
// SIGINT and SIGTERM stop cleanly with 130 and 143 (128 + signal); --jobs 1
// and --jobs 8 agree.
//
// "The same results": every file of the two trees, byte for byte, except
// the timing fields (RESULTS_FORMAT.md §7: `*_ms` keys of the JSON files,
// `*_ms` columns of frames.csv, the time_ms / cpu_ms rows of the
// aggregates) and the invocation's provenance (experiment.json's jobs, the
// git revision) — they describe the machine and the call, not the method;
// everything else is a function of config, data and code, so a resumed or
// parallel run that differs anywhere else has lost, duplicated or mixed up
// a frame.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "datasets/image_io.h"
#include "experiments/csv_table.h"
#include "experiments/frame_record.h"
#include "experiments/results_io.h"
#include "tests/experiments/cli/cli_runner.h"
#include "tests/experiments/mini_dataset.h"

extern char** environ;

namespace sg {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using ::testing::HasSubstr;

// Two datasets (3 mini-OSD frames + 2 generated Cornell-like frames, made
// by the run itself under _generated/) x 2 sweep points = 10 work items,
// with grasps, a few seconds in all: kills land in dataset generation,
// frames and the final tables.
std::string WriteConfig(const testing::ScratchDir& dir) {
  testing::WriteMiniOsd(dir.path() / "osd", 3);
  const std::string path = dir.File("kill.yaml");
  testing::WriteFileText(
      path,
      "name: kill\n"
      "bootstrap: {resamples: 100}\n"
      "datasets:\n"
      "  - kind: osd\n"
      "    root: " +
          (dir.path() / "osd").string() +
          "\n"
          "  - {kind: cornell, root: no-such-cornell, fallback: {count: 2, "
          "seed: 3}}\n"
          "methods:\n"
          "  - name: surfelgrasp\n"
          "    sweep: {surfels.sigma_px: [5, 7]}\n"
          "metrics: [boundary_recall, osd_precision_recall, cornell_grasp]\n");
  return path;
}

// A started `surfelgrasp` (not through a shell, so that signals reach it).
struct Child {
  pid_t pid = -1;
  std::string err_path;
};

Child Start(const std::vector<std::string>& args, const std::string& out,
            const std::string& err) {
  std::vector<std::string> argv = {SG_CLI_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (std::string& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  Child c;
  c.err_path = err;
  if (posix_spawn(&c.pid, SG_CLI_BINARY, &actions, nullptr, cargv.data(),
                  environ) != 0) {
    c.pid = -1;
  }
  posix_spawn_file_actions_destroy(&actions);
  return c;
}

// Waits for the child; the raw wait status.
int Wait(const Child& c) {
  int status = 0;
  while (waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

// True when `text` appeared on the child's stderr within `timeout_s`
// (false also when it exited before).
bool WaitForStderr(const Child& c, const std::string& text, double timeout_s) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (Clock::now() < end) {
    if (testing::ReadFileText(c.err_path).find(text) != std::string::npos)
      return true;
    int status = 0;
    if (waitpid(c.pid, &status, WNOHANG) == c.pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

std::vector<std::string> RunArgs(const std::string& config,
                                 const std::string& out, int jobs) {
  return {"experiment",  config,
          "--out",       out,
          "--jobs",      std::to_string(jobs),
          "--data-root", fs::path(out).parent_path().string()};
}

// Every file below `root`, relative, sorted.
std::vector<std::string> Files(const fs::path& root) {
  std::vector<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_regular_file()) {
      out.push_back(fs::relative(it->path(), root).generic_string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool IsTemporaryPath(const std::string& relative) {
  for (const auto& part : fs::path(relative)) {
    if (experiments::IsTemporaryName(part.string())) return true;
  }
  return false;
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A results file without its timings (see the top of the file), with the
// results directory `root` (named in run.json and experiment.json as the
// generated datasets' place) written as "<out>".
std::string WithoutTimings(const std::string& relative, std::string text,
                           const fs::path& root) {
  const std::string root_text = root.string();
  for (std::size_t at = text.find(root_text); at != std::string::npos;
       at = text.find(root_text, at)) {
    text.replace(at, root_text.size(), "<out>");
  }
  if (EndsWith(relative, ".csv")) {
    return testing::DropTimingRows(testing::DropTimingColumns(text));
  }
  if (!EndsWith(relative, ".json")) return text;
  return testing::KeepLines(text, [](const std::string& line) {
    // result.json / experiment.json: one "..._ms" key per line;
    // aggregate.json: one row object per line, named by its metric.
    if (line.find("_ms\": ") != std::string::npos) return false;
    // experiment.json's "jobs" records the invocation, not a result; the
    // git revision is read from the source tree when a run starts (a commit
    // during the test would change it).
    if (line.rfind("  \"jobs\": ", 0) == 0) return false;
    if (line.rfind("  \"git_revision\": ", 0) == 0) return false;
    if (line.rfind("  \"git_dirty\": ", 0) == 0) return false;
    return line.find("\"metric\": \"time_ms\"") == std::string::npos &&
           line.find("\"metric\": \"cpu_ms\"") == std::string::npos;
  });
}

// Whether a file written by the runner is whole: it parses, and a text
// file ends with its final newline (a prefix cut at a line end would parse).
::testing::AssertionResult IsWholeFile(const fs::path& root,
                                       const std::string& relative) {
  const std::string path = (root / relative).string();
  const std::string text = testing::ReadFileText(path);
  auto fail = [&](const std::string& why) {
    return ::testing::AssertionFailure() << relative << ": " << why;
  };
  if (EndsWith(relative, ".png")) {
    LabelImage labels;
    const Status s = ReadLabelPng(path, &labels);
    return s.ok() ? ::testing::AssertionSuccess() : fail(s.ToString());
  }
  if (!EndsWith(text, "\n")) return fail("no final newline");
  if (EndsWith(relative, "result.json")) {
    experiments::FrameRecord r;
    const Status s = experiments::ParseFrameRecord(text, path, &r);
    return s.ok() ? ::testing::AssertionSuccess() : fail(s.ToString());
  }
  if (EndsWith(relative, ".csv")) {
    experiments::CsvTable table;
    const Status s = experiments::CsvTable::Parse(text, path, &table);
    return s.ok() ? ::testing::AssertionSuccess() : fail(s.ToString());
  }
  try {
    const YAML::Node node = YAML::Load(text);  // JSON is YAML
    if (EndsWith(relative, ".json") && !node.IsMap()) return fail("not {}");
  } catch (const YAML::Exception& e) {
    return fail(e.what());
  }
  return ::testing::AssertionSuccess();
}

// The tree of a run that was stopped at some moment: every visible file
// whole (generated datasets: equal to the reference's, they are moved into
// place in one rename); temporaries are allowed (a rerun sweeps them).
void ExpectNoHalfWrittenFile(const fs::path& tree, const fs::path& reference) {
  for (const std::string& f : Files(tree)) {
    if (IsTemporaryPath(f)) continue;
    if (f.rfind("_generated/", 0) == 0) {
      EXPECT_EQ(testing::ReadFileText(tree / f),
                testing::ReadFileText(reference / f))
          << f;
      continue;
    }
    EXPECT_TRUE(IsWholeFile(tree, f));
  }
}

// The finished tree `b` equals `a` apart from timings: the same files (so
// no temporary is left), each with the same contents.
void ExpectSameResults(const fs::path& a, const fs::path& b) {
  const std::vector<std::string> fa = Files(a), fb = Files(b);
  EXPECT_EQ(fa, fb);
  for (const std::string& f : fb) {
    EXPECT_FALSE(IsTemporaryPath(f)) << f;
    if (f.rfind("_generated/", 0) != 0) {
      EXPECT_TRUE(IsWholeFile(b, f));
    }
  }
  for (const std::string& f : fa) {
    if (!fs::exists(b / f)) continue;
    EXPECT_EQ(WithoutTimings(f, testing::ReadFileText(a / f), a),
              WithoutTimings(f, testing::ReadFileText(b / f), b))
        << f;
  }
}

// frames/<id>/result.json of every finished frame, by path.
std::map<std::string, std::string> FinishedFrames(const fs::path& tree) {
  std::map<std::string, std::string> out;
  for (const std::string& f : Files(tree)) {
    if (EndsWith(f, "/result.json")) out[f] = testing::ReadFileText(tree / f);
  }
  return out;
}

class ExperimentInterruptTest : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ = WriteConfig(dir_);
    const auto start = Clock::now();
    const testing::CliResult r =
        testing::RunCli(RunArgs(config_, dir_.File("reference"), 2), dir_);
    reference_s_ = std::chrono::duration<double>(Clock::now() - start).count();
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_THAT(r.out, HasSubstr("10 frame runs, 0 already finished, 10 run"));
  }

  // Runs the config into `out` until it exits 0 (at most a few resumes).
  void FinishRun(const std::string& out) {
    for (int k = 0; k < 3; ++k) {
      const testing::CliResult r =
          testing::RunCli(RunArgs(config_, out, 2), dir_);
      if (r.exit_code == 0) return;
      ADD_FAILURE() << "exit " << r.exit_code << ": " << r.err;
    }
  }

  // Sends `signal_number` once the first frame finished; the exit status.
  int StopWith(int signal_number, const std::string& out) {
    const Child c = Start(RunArgs(config_, out, 2), dir_.File("sig_stdout.txt"),
                          dir_.File("sig_stderr.txt"));
    EXPECT_GT(c.pid, 0);
    // Not a terminal: one line per finished frame, "[1/10] ...".
    EXPECT_TRUE(WaitForStderr(c, "[1/10]", 120 + 20 * reference_s_))
        << testing::ReadFileText(c.err_path);
    kill(c.pid, signal_number);
    return Wait(c);
  }

  testing::ScratchDir dir_;
  std::string config_;
  double reference_s_ = 0;
};

TEST_F(ExperimentInterruptTest, KillNineAtRandomMomentsThenResumeIsLossless) {
  const fs::path out = dir_.File("killed");
  const fs::path reference = dir_.File("reference");
  std::mt19937 rng(20261213);
  int landed = 0;       // kills that hit a running process
  int temporaries = 0;  // kills after which a temporary was left
  std::string finished_after_kills;
  for (int attempt = 0; attempt < 12 && landed < 6; ++attempt) {
    const std::map<std::string, std::string> before = FinishedFrames(out);
    // Within the time the remaining work should take (start-up included),
    // so that most kills hit the run rather than its end.
    const double remaining = 1.0 - static_cast<double>(before.size()) / 10.0;
    std::uniform_real_distribution<double> delay_s(
        0.0, reference_s_ * (0.2 + 0.8 * remaining));
    const Child c =
        Start(RunArgs(config_, out.string(), 2), dir_.File("kill_stdout.txt"),
              dir_.File("kill_stderr.txt"));
    ASSERT_GT(c.pid, 0);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay_s(rng)));
    kill(c.pid, SIGKILL);
    const int status = Wait(c);
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) {
      ++landed;
    } else {
      ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
          << testing::ReadFileText(c.err_path);
    }
    SCOPED_TRACE("after kill " + std::to_string(attempt));
    ExpectNoHalfWrittenFile(out, reference);
    const std::vector<std::string> files = Files(out);
    temporaries += std::any_of(files.begin(), files.end(), IsTemporaryPath);
    // Nothing finished is lost or rewritten.
    const std::map<std::string, std::string> after = FinishedFrames(out);
    for (const auto& [path, text] : before) {
      ASSERT_TRUE(after.count(path)) << path << " was lost";
      EXPECT_EQ(after.at(path), text) << path << " was rewritten";
    }
    finished_after_kills += ' ';  // piecewise: GCC 12 -Wrestrict (105651)
    finished_after_kills += std::to_string(after.size());
  }
  std::cout << "kills that hit the run: " << landed
            << "; left a temporary: " << temporaries
            << "; frames finished after each:" << finished_after_kills
            << " of 10\n";
  EXPECT_GE(landed, 3) << "too few kills hit a running process";
  FinishRun(out.string());
  ExpectSameResults(reference, out);
}

TEST_F(ExperimentInterruptTest, SigintFinishesFramesInFlightAndExits130) {
  const std::string out = dir_.File("sigint");
  const int status = StopWith(SIGINT, out);
  ASSERT_TRUE(WIFEXITED(status)) << "died from signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string err = testing::ReadFileText(dir_.File("sig_stderr.txt"));
  EXPECT_THAT(err, HasSubstr("interrupted (SIGINT): rerun the same command"));
  // The frames in flight were finished: no temporary is left, every file
  // is whole, and the tables say the run was interrupted.
  for (const std::string& f : Files(out)) EXPECT_FALSE(IsTemporaryPath(f)) << f;
  ExpectNoHalfWrittenFile(out, dir_.File("reference"));
  EXPECT_THAT(testing::ReadFileText(fs::path(out) / "experiment.json"),
              HasSubstr("\"interrupted\": true"));
  FinishRun(out);
  ExpectSameResults(dir_.File("reference"), out);
}

TEST_F(ExperimentInterruptTest, SigtermFinishesFramesInFlightAndExits143) {
  const std::string out = dir_.File("sigterm");
  const int status = StopWith(SIGTERM, out);
  ASSERT_TRUE(WIFEXITED(status)) << "died from signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 143);
  EXPECT_THAT(testing::ReadFileText(dir_.File("sig_stderr.txt")),
              HasSubstr("interrupted (SIGTERM)"));
  for (const std::string& f : Files(out)) EXPECT_FALSE(IsTemporaryPath(f)) << f;
  ExpectNoHalfWrittenFile(out, dir_.File("reference"));
  FinishRun(out);
  ExpectSameResults(dir_.File("reference"), out);
}

TEST_F(ExperimentInterruptTest, JobsOneAndEightGiveTheSameResults) {
  for (int jobs : {1, 8}) {
    const std::string out = dir_.File("jobs" + std::to_string(jobs));
    const testing::CliResult r =
        testing::RunCli(RunArgs(config_, out, jobs), dir_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  ExpectSameResults(dir_.File("jobs1"), dir_.File("jobs8"));
  EXPECT_THAT(
      testing::ReadFileText(fs::path(dir_.File("jobs8")) / "experiment.json"),
      HasSubstr("\"jobs\": 8"));
}

}  // namespace
}  // namespace sg
