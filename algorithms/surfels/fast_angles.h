// Fast angle functions for the per-pixel loops of Sec. 3.1 (beta, gamma,
// phi, psi, alpha over every pixel of a frame). Abramowitz & Stegun 4.4.45:
// |error| <= 6.8e-5 rad, far below a 3.6-degree histogram bin or the
// comparator's angular scales; several times faster than std::acos and
// branch-light so loops over contiguous arrays vectorise.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sg {

// acos(x) for x clamped to [-1, 1].
// Written without branches (min/max, a 0/1 factor) so loops vectorise.
inline float FastAcos(float x) {
  x = std::min(1.0f, std::max(-1.0f, x));
  const float ax = std::fabs(x);
  const float r =
      __builtin_sqrtf(1.0f - ax) *
      (1.5707288f + ax * (-0.2121144f + ax * (0.0742610f - 0.0187293f * ax)));
  // pi - r below 0, as r + (pi - 2 r); a select rather than a 0/1 factor
  // (one multiply less per call; the same bits: r is finite and >= 0, so
  // 0 * (pi - 2 r) was +0 and r + 0 = r).
  return r + (x < 0.0f ? std::numbers::pi_v<float> - 2.0f * r : 0.0f);
}

}  // namespace sg

namespace sg {

// atan2(y, x) with |error| <= 1e-5 rad (odd minimax polynomial of atan on
// [0, 1] plus octant reduction); exact quadrant handling, atan2(0, 0) = 0.
inline float FastAtan2(float y, float x) {
  constexpr float kPi = std::numbers::pi_v<float>;
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float mx = ax > ay ? ax : ay, mn = ax > ay ? ay : ax;
  if (mx == 0.0f) return 0.0f;
  const float a = mn / mx, s = a * a;
  float r = ((((-0.0134804f * s + 0.0574773f) * s - 0.1212390f) * s + 0.1956359f) * s -
             0.3329946f) * s * a + 0.9999956f * a;
  if (ay > ax) r = 0.5f * kPi - r;
  if (x < 0.0f) r = kPi - r;
  return y < 0.0f ? -r : r;
}

}  // namespace sg
