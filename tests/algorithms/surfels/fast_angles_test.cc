#include "algorithms/surfels/fast_angles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace sg {
namespace {

// FastAcos before session 8 (a 0/1 factor instead of the select).
float FastAcosWithFactor(float x) {
  x = std::min(1.0f, std::max(-1.0f, x));
  const float ax = std::fabs(x);
  const float r =
      __builtin_sqrtf(1.0f - ax) *
      (1.5707288f + ax * (-0.2121144f + ax * (0.0742610f - 0.0187293f * ax)));
  const float negative = static_cast<float>(x < 0.0f);
  return r + negative * (std::numbers::pi_v<float> - 2.0f * r);
}

// Every 4099th bit pattern (about a million floats of every exponent, both
// signs, NaNs and infinities among them) and the special values: the same
// bits as the former form, and within 6.8e-5 rad of acos on [-1, 1].
TEST(FastAnglesTest, FastAcosKeepsItsBitsAndAccuracy) {
  std::size_t mismatches = 0;
  double max_error = 0.0;
  auto check = [&](float x) {
    const float got = FastAcos(x);
    mismatches += std::bit_cast<std::uint32_t>(got) !=
                  std::bit_cast<std::uint32_t>(FastAcosWithFactor(x));
    if (std::abs(x) <= 1.0f)
      max_error = std::max(max_error, std::abs(got - std::acos(double{x})));
  };
  for (std::uint64_t bits = 0; bits < (1ull << 32); bits += 4099) {
    check(std::bit_cast<float>(static_cast<std::uint32_t>(bits)));
  }
  for (float x : {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f,
                  std::numeric_limits<float>::quiet_NaN(),
                  std::numeric_limits<float>::infinity(),
                  -std::numeric_limits<float>::infinity()}) {
    check(x);
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_LT(max_error, 6.8e-5);
}

}  // namespace
}  // namespace sg
