// Hostile frames for robustness tests (issue #12): degenerate, extreme and
// malformed inputs that every method and `surfelgrasp process` must answer
// with a clean result or a clear error — never a crash, hang or unbounded
// memory. Header-only; users link sg::datasets (for the synthetic scenes).
#pragma once

#include <cctype>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "algorithms/core/frame.h"
#include "datasets/synthetic/test_scenes.h"

namespace sg::testing {

namespace hostile_internal {

inline constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
inline constexpr float kInf = std::numeric_limits<float>::infinity();

// A fronto-parallel plane at depth z_m over the whole image.
inline Frame Plane(const std::string& id, int width, int height, float z_m) {
  Frame f = Frame::Allocate(id, width, height);
  f.intrinsics.cx_px = (width - 1) / 2.0f;
  f.intrinsics.cy_px = (height - 1) / 2.0f;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      f.points[i] = f.intrinsics.BackProject(static_cast<float>(u),
                                             static_cast<float>(v), z_m);
      f.colors[i] = {static_cast<std::uint8_t>(u), 90,
                     static_cast<std::uint8_t>(v)};
    }
  }
  return f;
}

inline Frame Scene(const std::string& id, int width, int height) {
  synth::TestSceneOptions o;
  o.width = width;
  o.height = height;
  o.intrinsics.cx_px = (width - 1) / 2.0f;
  o.intrinsics.cy_px = (height - 1) / 2.0f;
  // Keep the scene the same angular size as at 640 x 480.
  o.intrinsics.fx_px = o.intrinsics.fy_px = 525.0f * width / 640.0f;
  Frame f = synth::MakeSmallBoxOnBox(o);
  f.id = id;
  return f;
}

}  // namespace hostile_internal

// Every hostile frame, cheap to list: each is built on demand by make().
// The large 2000 x 1500 one is included only when `include_large`.
struct HostileFrameSpec {
  std::string name;
  std::function<Frame()> make;
  // False when the frame cannot be stored in a PCD as it is: the PCD reader
  // turns a point with any non-finite coordinate into an invalid pixel, so
  // such frames only reach the methods directly.
  bool survives_pcd = true;
  // True when no point of the frame is valid (x, y and z all finite): every
  // method must then fail with a Status (the conformance contract), and
  // `process` must exit 1.
  bool no_valid_point = false;
};

inline std::vector<HostileFrameSpec> HostileFrameSpecs(
    bool include_large = true) {
  using namespace hostile_internal;
  std::vector<HostileFrameSpec> out;
  out.push_back({"all_nan", [] { return Frame::Allocate("all_nan", 64, 48); },
                 true, true});
  // Finite depth everywhere, NaN x everywhere: no valid point (DESIGN §2),
  // although a z-only validity test would see a whole scene. The PCD
  // reader turns these points invalid too, so `process` sees the same.
  out.push_back({"nan_x_finite_z",
                 [] {
                   Frame f = Scene("nan_x_finite_z", 160, 120);
                   for (auto& p : f.points) p.x() = kNaN;
                   return f;
                 },
                 true, true});
  out.push_back({"one_valid_point", [] {
                   Frame f = Frame::Allocate("one_valid_point", 64, 48);
                   f.points[48 / 2 * 64 + 32] = {0.0f, 0.0f, 1.0f};
                   return f;
                 }});
  out.push_back({"one_by_one", [] { return Plane("one_by_one", 1, 1, 1.0f); }});
  if (include_large) {
    out.push_back({"large_2000x1500",
                   [] { return Scene("large_2000x1500", 2000, 1500); }});
  }
  out.push_back({"unorganized", [] {
                   Frame f = Scene("unorganized", 640, 480);
                   Frame u = Frame::Allocate("unorganized", 0, 1);
                   for (std::size_t i = 0; i < f.size(); ++i) {
                     if (!f.IsValid(i)) continue;
                     u.points.push_back(f.points[i]);
                     u.colors.push_back(f.colors[i]);
                   }
                   u.width = static_cast<int>(u.points.size());
                   return u;
                 }});
  // Valid depth, NaN x or y on every third valid point: invalid points
  // (Frame::IsValid) amid valid ones.
  out.push_back({"nan_xy_coordinates",
                 [] {
                   Frame f = Scene("nan_xy_coordinates", 160, 120);
                   for (std::size_t i = 0; i < f.size(); i += 3) {
                     if (f.IsValid(i)) f.points[i][i % 2] = kNaN;
                   }
                   return f;
                 },
                 false});
  out.push_back({"infinite_coordinates",
                 [] {
                   Frame f = Scene("infinite_coordinates", 160, 120);
                   for (std::size_t i = 0; i < f.size(); i += 5) {
                     if (!f.IsValid(i)) continue;
                     const int axis = static_cast<int>(i % 3);
                     f.points[i][axis] = (i % 2) ? kInf : -kInf;
                   }
                   return f;
                 },
                 false});
  out.push_back({"all_points_identical", [] {
                   Frame f = Frame::Allocate("all_points_identical", 64, 48);
                   for (auto& p : f.points) p = {0.1f, -0.05f, 1.0f};
                   for (auto& c : f.colors) c = {200, 30, 30};
                   return f;
                 }});
  out.push_back({"depth_1e-6m", [] { return Plane("depth_1e-6m", 64, 48, 1e-6f); }});
  out.push_back({"depth_1e6m", [] { return Plane("depth_1e6m", 64, 48, 1e6f); }});
  out.push_back(
      {"depth_negative", [] { return Plane("depth_negative", 64, 48, -1.0f); }});
  out.push_back({"constant_colour", [] {
                   Frame f = Scene("constant_colour", 320, 240);
                   for (auto& c : f.colors) c = {128, 128, 128};
                   return f;
                 }});
  out.push_back({"pure_noise", [] {
                   Frame f = Frame::Allocate("pure_noise", 160, 120);
                   std::mt19937 rng(12);
                   std::uniform_real_distribution<float> xy(-0.5f, 0.5f),
                       z(0.5f, 2.0f);
                   std::uniform_int_distribution<int> c(0, 255);
                   for (std::size_t i = 0; i < f.size(); ++i) {
                     f.points[i] = {xy(rng), xy(rng), z(rng)};
                     f.colors[i] = {static_cast<std::uint8_t>(c(rng)),
                                    static_cast<std::uint8_t>(c(rng)),
                                    static_cast<std::uint8_t>(c(rng))};
                   }
                   return f;
                 }});
  // A tilted table seen from above, nothing on it.
  out.push_back({"plane_no_object", [] {
                   Frame f = Frame::Allocate("plane_no_object", 320, 240);
                   f.intrinsics.cx_px = 159.5f;
                   f.intrinsics.cy_px = 119.5f;
                   for (int v = 0; v < f.height; ++v) {
                     for (int u = 0; u < f.width; ++u) {
                       const std::size_t i =
                           static_cast<std::size_t>(v) * f.width + u;
                       const float z = 0.9f + 0.002f * v;
                       f.points[i] = f.intrinsics.BackProject(
                           static_cast<float>(u), static_cast<float>(v), z);
                       f.colors[i] = {180, 170, 150};
                     }
                   }
                   return f;
                 }});
  return out;
}

// A gtest-safe name for a spec ("depth_1e-6m" -> "depth_1e_6m").
inline std::string HostileTestName(std::string name) {
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

}  // namespace sg::testing
