#include "experiments/experiment_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "experiments/experiment_merge.h"
#include "tests/experiments/mini_dataset.h"
#include "tests/support/test_data.h"

namespace sg::experiments {
namespace {

namespace fs = std::filesystem;
using testing::DropTimingColumns;
using testing::DropTimingRows;
using ::testing::HasSubstr;
using testing::ReadFileText;

// 2 sweep points x (3 frames + 1 unreadable) = 8 work items.
class ExperimentRunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::WriteMiniOsd(scratch_.path() / "osd", 3, /*corrupt_last=*/true);
    const std::string yaml =
        "name: mini\n"
        "bootstrap: {resamples: 200}\n"
        "datasets:\n"
        "  - kind: osd\n"
        "    root: " +
        (scratch_.path() / "osd").string() +
        "\n"
        "methods:\n"
        "  - name: surfelgrasp\n"
        "    set: {refinement: none, run_grasping: false}\n"
        "    sweep: {surfels.sigma_px: [5, 7]}\n"
        "metrics: [boundary_recall, undersegmentation, osd_precision_recall]\n";
    ASSERT_TRUE(ParseExperimentConfig(yaml, "mini.yaml", &config_).ok());
  }

  ExperimentRunSummary Run(const std::string& out, int jobs, int shard = 0,
                           int shards = 1) {
    ExperimentRunOptions o;
    o.out_dir = (scratch_.path() / out).string();
    o.jobs = jobs;
    o.shard_index = shard;
    o.shard_count = shards;
    o.progress = ProgressStyle::kOff;
    std::ostringstream log;
    ExperimentRunSummary s;
    const Status status = RunExperiment(config_, o, log, &s);
    EXPECT_TRUE(status.ok()) << status.ToString();
    return s;
  }

  fs::path Dir(const std::string& out) const { return scratch_.path() / out; }

  // Everything but the timings must agree.
  void ExpectSameResults(const std::string& a, const std::string& b) {
    for (const char* run : {"surfelgrasp_osd-learn_sigma_px-5",
                            "surfelgrasp_osd-learn_sigma_px-7"}) {
      SCOPED_TRACE(run);
      const fs::path ra = Dir(a) / run, rb = Dir(b) / run;
      EXPECT_EQ(DropTimingColumns(ReadFileText(ra / "frames.csv")),
                DropTimingColumns(ReadFileText(rb / "frames.csv")));
      EXPECT_EQ(ReadFileText(ra / "objects.csv"),
                ReadFileText(rb / "objects.csv"));
      EXPECT_EQ(DropTimingRows(ReadFileText(ra / "aggregate.csv")),
                DropTimingRows(ReadFileText(rb / "aggregate.csv")));
      EXPECT_EQ(ReadFileText(ra / "run.json"), ReadFileText(rb / "run.json"));
      for (const char* frame : {"learn0", "learn1", "learn2"}) {
        for (const char* file : {"surfels.png", "objects.png"}) {
          const fs::path fa = ra / "frames" / frame / file;
          ASSERT_TRUE(fs::exists(fa)) << fa;
          EXPECT_EQ(ReadFileText(fa),
                    ReadFileText(rb / "frames" / frame / file))
              << frame << "/" << file;
        }
      }
    }
    EXPECT_EQ(DropTimingRows(ReadFileText(Dir(a) / "summary.csv")),
              DropTimingRows(ReadFileText(Dir(b) / "summary.csv")));
  }

  testing::ScratchDir scratch_;
  ExperimentConfig config_;
};

TEST_F(ExperimentRunnerTest, RecordsFailingFrameAndWritesTables) {
  const ExperimentRunSummary s = Run("one", 1);
  EXPECT_EQ(s.items, 8u);
  EXPECT_EQ(s.ran, 8u);
  EXPECT_EQ(s.failed, 2u);  // learn3 in both runs
  const fs::path run = Dir("one") / "surfelgrasp_osd-learn_sigma_px-5";
  const std::string frames = ReadFileText(run / "frames.csv");
  EXPECT_THAT(frames, HasSubstr("frame,index,category,status,error,notes,"
                                "time_ms,cpu_ms,segments,objects,grasps,"
                                "boundary_recall_3d,"));
  EXPECT_THAT(frames, HasSubstr("learn3,3,,failed,load: malformed data: "));
  EXPECT_THAT(frames, HasSubstr("learn1,1,stacked boxes,ok,"));
  const std::string result =
      ReadFileText(run / "frames" / "learn3" / "result.json");
  EXPECT_THAT(result, HasSubstr("\"status\": \"failed\""));
  const std::string aggregate = ReadFileText(run / "aggregate.csv");
  EXPECT_THAT(aggregate, HasSubstr("metric,group,over,n,n_failed,mean,std,"
                                   "ci_low,ci_high,min,max\n"));
  EXPECT_THAT(aggregate, HasSubstr("boundary_recall_3d,all,frames,3,1,"));
  EXPECT_THAT(aggregate, HasSubstr("osd_part_precision,all,objects,"));
  EXPECT_THAT(aggregate,
              HasSubstr("osd_object_recall,category:stacked boxes,frames,1,"));
  const std::string run_json = ReadFileText(run / "run.json");
  EXPECT_THAT(run_json, HasSubstr("\"sweep\": {\"surfels.sigma_px\": \"5\"}"));
  EXPECT_THAT(run_json, HasSubstr("\"fallback\": false"));
  EXPECT_THAT(run_json, HasSubstr("\"sigma_px\": 5"));
  EXPECT_THAT(ReadFileText(Dir("one") / "summary.csv"),
              HasSubstr("surfelgrasp_osd-learn_sigma_px-7,surfelgrasp,"
                        "surfelgrasp,osd,learn,part,0,sigma_px-7,"
                        "surfels.sigma_px=7,"));
}

TEST_F(ExperimentRunnerTest, JobsResumeAndShardsGiveTheSameResults) {
  Run("serial", 1);
  Run("parallel", 4);
  ExpectSameResults("serial", "parallel");
  // As many threads as work items: every item on a thread of its own
  // (under TSan, `./run test --tsan`, the check that the runner is race
  // free).
  Run("parallel8", 8);
  ExpectSameResults("serial", "parallel8");

  // A simulated kill -9: one frame lost its result.json and holds a
  // half-written label image and a temporary file; derived files are gone.
  const fs::path run = Dir("parallel") / "surfelgrasp_osd-learn_sigma_px-7";
  fs::remove(run / "frames" / "learn1" / "result.json");
  testing::WriteFileText(run / "frames" / "learn1" / "surfels.png", "\x89PN");
  testing::WriteFileText(run / "frames" / "learn2" / ".result.tmp123.json",
                         "{\"frame\": ");
  fs::remove(run / "frames.csv");
  fs::remove(run / "aggregate.csv");
  const ExperimentRunSummary resumed = Run("parallel", 2);
  EXPECT_EQ(resumed.skipped, 7u);
  EXPECT_EQ(resumed.ran, 1u);
  EXPECT_FALSE(fs::exists(run / "frames" / "learn2" / ".result.tmp123.json"));
  ExpectSameResults("serial", "parallel");

  // Three shards and a merge.
  for (int i = 0; i < 3; ++i) Run("shard" + std::to_string(i), 2, i, 3);
  std::ostringstream log;
  MergeSummary merged;
  const Status status = MergeExperiments(
      {Dir("shard0").string(), Dir("shard1").string(), Dir("shard2").string()},
      Dir("merged").string(), log, &merged);
  ASSERT_TRUE(status.ok()) << status.ToString();
  EXPECT_EQ(merged.frames_copied, 8u);
  ExpectSameResults("serial", "merged");
  EXPECT_THAT(ReadFileText(Dir("merged") / "experiment.json"),
              HasSubstr("\"shard\": \"merged\""));
}

TEST_F(ExperimentRunnerTest, RefusesToResumeWithOtherOptions) {
  Run("out", 1, 0, 4);
  config_.methods[0].set.emplace_back("surfels.min_surfel_core_px", "40");
  ExperimentRunOptions o;
  o.out_dir = Dir("out").string();
  o.progress = ProgressStyle::kOff;
  std::ostringstream log;
  ExperimentRunSummary s;
  const Status status = RunExperiment(config_, o, log, &s);
  EXPECT_FALSE(status.ok());
  EXPECT_THAT(status.message(), HasSubstr("started with other options"));
}

TEST_F(ExperimentRunnerTest, MergeRejectsShardsOfAnotherExperiment) {
  Run("a", 1, 0, 8);
  config_.name = "other";
  Run("b", 1, 1, 8);
  std::ostringstream log;
  MergeSummary merged;
  const Status status = MergeExperiments({Dir("a").string(), Dir("b").string()},
                                         Dir("m").string(), log, &merged);
  EXPECT_FALSE(status.ok());
  EXPECT_THAT(status.message(), HasSubstr("experiment 'other' differs"));
}

TEST_F(ExperimentRunnerTest, MissingRootFallsBackToGeneratedData) {
  const std::string yaml =
      "name: fb\n"
      "bootstrap: {resamples: 50}\n"
      "datasets:\n"
      "  - {kind: cornell, root: no-such-cornell, fallback: {count: 1, seed: "
      "4}}\n"
      "methods:\n"
      "  - name: surfelgrasp\n"
      "    set: {refinement: none}\n"
      "metrics: [cornell_grasp]\n";
  ASSERT_TRUE(ParseExperimentConfig(yaml, "fb.yaml", &config_).ok());
  ExperimentRunOptions o;
  o.out_dir = Dir("fb").string();
  o.data_root = scratch_.path().string();
  o.progress = ProgressStyle::kOff;
  std::ostringstream log;
  ExperimentRunSummary s;
  const Status status = RunExperiment(config_, o, log, &s);
  ASSERT_TRUE(status.ok()) << status.ToString();
  EXPECT_THAT(log.str(),
              HasSubstr("warning: dataset cornell 'no-such-cornell'"));
  EXPECT_THAT(log.str(),
              HasSubstr("using 1 generated cornell frames (seed 4)"));
  const fs::path run = Dir("fb") / "surfelgrasp_synthcornell-all";
  EXPECT_THAT(ReadFileText(run / "run.json"), HasSubstr("\"fallback\": true"));
  EXPECT_THAT(
      ReadFileText(Dir("fb") / "experiment.json"),
      HasSubstr("\"fallbacks\": [{\"dataset\": \"cornell:no-such-cornell\""));
  EXPECT_THAT(ReadFileText(run / "frames.csv"), HasSubstr("pcd"));
  EXPECT_TRUE(fs::is_directory(Dir("fb") / "_generated" / "cornell-n1-s4"));
}

}  // namespace
}  // namespace sg::experiments
