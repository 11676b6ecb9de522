// Hostile frames (issue #12) through `surfelgrasp process` with every
// registered method: each run ends with exit 0 and the five outputs, or
// exit 1 and one line on stderr naming the input — never a crash (signal),
// a hang (killed by the time limit) or unbounded memory (peak RSS bound).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "datasets/image_io.h"
#include "datasets/pcd_io.h"
#include "experiments/method_registry.h"
#include "tests/experiments/cli/cli_runner.h"
#include "tests/support/hostile_frames.h"

namespace sg {
namespace {

namespace fs = std::filesystem;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// Wall-clock limit of one run (a hang is killed and fails the test), and
// the peak resident memory a run may reach: a 2000 x 1500 frame is 3 M
// points, about 100 MB of input; 4 GB leaves ample room for any method but
// catches allocations that grow without bound. Sanitizers slow runs and
// inflate memory, hence the larger limits.
constexpr int kTimeLimitS = kSanitized ? 1800 : 600;
constexpr long kPeakRssLimitKb = kSanitized ? 8L << 20 : 4L << 20;

// `surfelgrasp process` under `timeout`; the exit code is -1 when the run
// died from a signal (crash or the time limit).
testing::CliResult RunLimited(const std::vector<std::string>& args,
                              const testing::ScratchDir& dir) {
  std::string command = "timeout -s KILL " + std::to_string(kTimeLimitS) +
                        " " + testing::ShellQuote(SG_CLI_BINARY);
  // Appended piecewise: GCC 12 reports a false -Wrestrict for
  // "literal" + std::string&& here (GCC bug 105651).
  for (const std::string& a : args) {
    command += ' ';
    command += testing::ShellQuote(a);
  }
  const std::string out = dir.File("stdout.txt"), err = dir.File("stderr.txt");
  command += " >" + testing::ShellQuote(out) + " 2>" + testing::ShellQuote(err);
  const int status = std::system(command.c_str());
  testing::CliResult r;
  // timeout exits 137 (128 + SIGKILL) when it kills; the shell reports a
  // crash of the binary as 128 + signal too.
  if (status != -1 && WIFEXITED(status) && WEXITSTATUS(status) < 128)
    r.exit_code = WEXITSTATUS(status);
  r.out = testing::ReadWholeFile(out);
  r.err = testing::ReadWholeFile(err);
  return r;
}

using Param = std::tuple<std::string, std::string>;  // method, frame

class ProcessHostileTest : public ::testing::TestWithParam<Param> {};

TEST_P(ProcessHostileTest, CleanResultOrClearError) {
  const auto& [method, frame_name] = GetParam();
  Frame frame;
  bool no_valid_point = false;
  for (const auto& spec : testing::HostileFrameSpecs()) {
    if (spec.name != frame_name) continue;
    frame = spec.make();
    no_valid_point = spec.no_valid_point;
  }
  ASSERT_FALSE(frame.id.empty());
  testing::ScratchDir dir;
  const std::string input = dir.File(frame_name + ".pcd");
  ASSERT_TRUE(WritePcd(input, frame, PcdEncoding::kBinary).ok());
  const std::string out = dir.File("out");
  const testing::CliResult r = RunLimited(
      {"process", input, "--out", out, "--method", method}, dir);
  ASSERT_NE(r.exit_code, -1) << "crashed or exceeded " << kTimeLimitS
                             << " s; stderr: " << r.err;
  if (no_valid_point) {
    EXPECT_EQ(r.exit_code, 1) << r.err;
  }
  if (r.exit_code == 0) {
    EXPECT_EQ(r.err, "");
    for (const char* name : {"surfels.png", "objects.png", "grasps.json",
                             "overlay.png", "report.json"}) {
      EXPECT_TRUE(fs::exists(fs::path(out) / name)) << name;
    }
    LabelImage objects;
    ASSERT_TRUE(ReadLabelPng(out + "/objects.png", &objects).ok());
    EXPECT_EQ(objects.width(), frame.width);
    EXPECT_EQ(objects.height(), frame.height);
  } else {
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.ErrLines(), 1) << r.err;
    EXPECT_NE(r.err.find(input), std::string::npos) << r.err;
  }
  rusage usage{};
  ASSERT_EQ(getrusage(RUSAGE_CHILDREN, &usage), 0);
  EXPECT_LT(usage.ru_maxrss, kPeakRssLimitKb)
      << "peak RSS of a child so far, kB";
}

std::vector<std::string> PcdFrameNames() {
  std::vector<std::string> names;
  for (const auto& spec : testing::HostileFrameSpecs()) {
    if (spec.survives_pcd) names.push_back(spec.name);
  }
  return names;
}

INSTANTIATE_TEST_SUITE_P(
    EveryMethod, ProcessHostileTest,
    ::testing::Combine(::testing::ValuesIn(experiments::KnownMethodNames()),
                       ::testing::ValuesIn(PcdFrameNames())),
    [](const ::testing::TestParamInfo<Param>& info) {
      return testing::HostileTestName(std::get<0>(info.param) + "_" +
                                      std::get<1>(info.param));
    });

}  // namespace
}  // namespace sg
