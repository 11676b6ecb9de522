#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "datasets/pcd_io.h"
#include "datasets/synthetic/test_scenes.h"
#include "tests/experiments/cli/cli_runner.h"

namespace sg {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// A pcd-dir of three generated 320x240 frames (small, so the test is quick).
std::string WritePcdDir(const testing::ScratchDir& dir) {
  const fs::path frames = dir.path() / "frames";
  fs::create_directories(frames);
  synth::TestSceneOptions options;
  options.width = 320, options.height = 240;
  options.intrinsics.fx_px = options.intrinsics.fy_px = 262.5f;
  options.intrinsics.cx_px = 159.5f, options.intrinsics.cy_px = 119.5f;
  const Frame scenes[] = {synth::MakeSmallBoxOnBox(options),
                          synth::MakeCylinderOnTable(options),
                          synth::MakeBoxOnTable(synth::BoxView::kRotated45, options)};
  for (int k = 0; k < 3; ++k) {
    // Built piecewise: GCC 12 reports a false -Wrestrict for
    // "literal" + std::string&& here (GCC bug 105651).
    std::string name = "f";
    name += std::to_string(k);
    name += ".pcd";
    const std::string path = (frames / name).string();
    EXPECT_TRUE(WritePcd(path, scenes[k], PcdEncoding::kBinaryCompressed).ok());
  }
  return frames.string();
}

TEST(StreamCommandTest, EveryFrameInOrderWithOutputs) {
  testing::ScratchDir dir;
  const std::string frames = WritePcdDir(dir);
  const std::string out = dir.File("out");
  const testing::CliResult r =
      testing::RunCli({"stream", "--source", "pcd-dir:" + frames, "--fps", "0", "--out", out,
                       "--set", "refinement.max_iterations=2"},
                      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("3 received, 3 processed, 0 dropped"));
  EXPECT_THAT(r.out, HasSubstr("latency"));
  EXPECT_THAT(r.out, HasSubstr("p99"));
  for (const char* id : {"f0", "f1", "f2"}) {
    for (const char* name : {"surfels.png", "objects.png", "grasps.json", "report.json"}) {
      EXPECT_TRUE(fs::exists(fs::path(out) / id / name)) << id << "/" << name;
    }
  }
}

// At a replay rate far above what the method sustains, frames are dropped
// but the stream ends and reports them; nothing is written without --out.
TEST(StreamCommandTest, DropsFramesWhenBehind) {
  testing::ScratchDir dir;
  const std::string frames = WritePcdDir(dir);
  const testing::CliResult r =
      testing::RunCli({"stream", "--source", "pcd-dir:" + frames, "--fps", "1000"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("3 received"));
  EXPECT_THAT(r.out, HasSubstr("dropped"));
  EXPECT_THAT(r.out, HasSubstr("p50"));
}

TEST(StreamCommandTest, ClearErrors) {
  testing::ScratchDir dir;
  testing::CliResult r = testing::RunCli({"stream", "--source", "openni2"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("openni2"));
  r = testing::RunCli({"stream", "--source", "pcd-dir:" + dir.File("missing")}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("not a directory"));
  r = testing::RunCli({"stream", "--source", "pcd-dir:" + dir.path().string()}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("no .pcd file"));
  r = testing::RunCli({"stream", "--source", "kinect"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("expected openni2 or pcd-dir:DIR"));
  r = testing::RunCli({"stream"}, dir);
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace sg
