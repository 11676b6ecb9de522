// Hostile frames (issue #12) through every registered method, in process and
// without the PCD reader's clean-up: frames with NaN or infinite x/y beside
// a valid depth reach the methods only this way. Each gives a clean result
// (label images of the frame's size, non-finite points unlabeled) or a
// failed Status with a message. The 2000 x 1500 frame runs in cli_tests.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <tuple>

#include "experiments/method_registry.h"
#include "experiments/run_options.h"
#include "tests/support/hostile_frames.h"

namespace sg::experiments {
namespace {

using Param = std::tuple<std::string, std::string>;  // method, frame

class MethodHostileTest : public ::testing::TestWithParam<Param> {};

TEST_P(MethodHostileTest, CleanResultOrClearError) {
  const auto& [method_name, frame_name] = GetParam();
  Frame frame;
  bool no_valid_point = false;
  for (const auto& spec : testing::HostileFrameSpecs(false)) {
    if (spec.name != frame_name) continue;
    frame = spec.make();
    no_valid_point = spec.no_valid_point;
  }
  ASSERT_FALSE(frame.id.empty());
  std::unique_ptr<Method> method;
  ASSERT_TRUE(CreateMethod(method_name, &method).ok());
  PipelineResult r;
  const Status s = method->Run(frame, RunOptions{}, &r);
  // No valid point (e.g. NaN x with finite z everywhere): a failed Status,
  // never a result computed from the finite depths.
  if (no_valid_point) {
    EXPECT_FALSE(s.ok());
  }
  if (!s.ok()) {
    EXPECT_FALSE(s.message().empty());
    return;
  }
  // Over-segmentation baselines (slic, quickshift, gbh, vccs) produce no
  // objects: their object_labels stay empty. Every label image produced
  // matches the frame and leaves invalid pixels 0.
  const SegmentationResult& seg = r.segmentation;
  for (const LabelImage* labels : {&seg.surfel_labels, &seg.object_labels}) {
    if (labels->width() == 0 && labels == &seg.object_labels) continue;
    ASSERT_EQ(labels->width(), frame.width);
    ASSERT_EQ(labels->height(), frame.height);
    std::size_t labelled_invalid = 0;
    for (std::size_t i = 0; i < frame.size(); ++i) {
      if (!frame.points[i].allFinite() && (*labels)[i] != kUnlabeled)
        ++labelled_invalid;
    }
    EXPECT_EQ(labelled_invalid, 0u);
  }
  for (const Grasp& g : r.grasps) EXPECT_TRUE(std::isfinite(g.score));
}

std::vector<std::string> FrameNames() {
  std::vector<std::string> names;
  for (const auto& spec : testing::HostileFrameSpecs(false))
    names.push_back(spec.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(
    EveryMethod, MethodHostileTest,
    ::testing::Combine(::testing::ValuesIn(KnownMethodNames()),
                       ::testing::ValuesIn(FrameNames())),
    [](const ::testing::TestParamInfo<Param>& info) {
      return testing::HostileTestName(std::get<0>(info.param) + "_" +
                                      std::get<1>(info.param));
    });

}  // namespace
}  // namespace sg::experiments
