// Hostile frames (issue #12) straight through the paper's pipeline, without
// the PCD reader's clean-up in between: every frame gives a clean result or
// a failed Status with a message, never a crash or a hang.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "algorithms/pipeline.h"
#include "tests/support/hostile_frames.h"

namespace sg {
namespace {

// A clean result: label images of the frame's size, unlabeled wherever the
// point is not finite, grasps with finite numbers.
void ExpectCleanResult(const Frame& frame, const PipelineResult& r) {
  const SegmentationResult& s = r.segmentation;
  ASSERT_EQ(s.surfel_labels.width(), frame.width);
  ASSERT_EQ(s.surfel_labels.height(), frame.height);
  ASSERT_EQ(s.object_labels.width(), frame.width);
  ASSERT_EQ(s.object_labels.height(), frame.height);
  std::size_t labelled_invalid = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!frame.points[i].allFinite() &&
        (s.surfel_labels[i] != kUnlabeled || s.object_labels[i] != kUnlabeled))
      ++labelled_invalid;
  }
  EXPECT_EQ(labelled_invalid, 0u);
  for (const Grasp& g : r.grasps) {
    EXPECT_TRUE(std::isfinite(g.score));
    EXPECT_TRUE(g.p_g.allFinite() && g.q_g.allFinite());
  }
}

// The 2000 x 1500 frame runs through the CLI test (cli_tests) instead.
class PipelineHostileTest : public ::testing::TestWithParam<std::string> {};

TEST_P(PipelineHostileTest, CleanResultOrClearError) {
  for (const auto& spec : testing::HostileFrameSpecs(false)) {
    if (spec.name != GetParam()) continue;
    const Frame frame = spec.make();
    PipelineResult r;
    const Status s = SurfelGraspPipeline().Run(frame, MethodOptions{}, &r);
    if (spec.no_valid_point) {
      EXPECT_EQ(frame.CountValid(), 0u);
      ASSERT_FALSE(s.ok());
      EXPECT_NE(s.message().find("no valid point"), std::string::npos)
          << s.message();
      return;
    }
    if (s.ok()) {
      ExpectCleanResult(frame, r);
    } else {
      EXPECT_FALSE(s.message().empty());
    }
    return;
  }
  FAIL() << "no hostile frame " << GetParam();
}

std::vector<std::string> Names() {
  std::vector<std::string> names;
  for (const auto& spec : testing::HostileFrameSpecs(false))
    names.push_back(spec.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(
    AllFrames, PipelineHostileTest, ::testing::ValuesIn(Names()),
    [](const ::testing::TestParamInfo<std::string>& info) {
      return testing::HostileTestName(info.param);
    });

}  // namespace
}  // namespace sg
