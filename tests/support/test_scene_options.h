// Generator options shared by the kernel-equivalence tests.
#pragma once

#include <cstdint>

#include "datasets/synthetic/test_scenes.h"

namespace sg::testing {

// The 320x240 centre of a Kinect image with the generator's sensor noise:
// small enough for a plain reference implementation, noisy enough to give
// many segments and equivalences.
inline synth::TestSceneOptions NoisyKinectCentre(std::uint64_t seed) {
  synth::TestSceneOptions o;
  o.sensor_model = synth::SensorModelOptions();
  o.seed = seed;
  o.width = 320, o.height = 240;
  o.intrinsics.cx_px -= 160, o.intrinsics.cy_px -= 120;
  return o;
}

}  // namespace sg::testing
