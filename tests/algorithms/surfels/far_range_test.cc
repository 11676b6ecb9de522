// The surfel stage on Kinect depth at the WRGBD range (1-1.5 m): the
// noise-adaptive normal window (NormalOptions::target_noise_rad,
// paper/method_notes.md "Far range: the noise-adaptive normal window").
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "algorithms/surfels/surfel_segmenter.h"
#include "datasets/synthetic/objects.h"
#include "datasets/synthetic/test_scenes.h"

namespace sg {
namespace {

// The centre 320 x 240 of a 640 x 480 WRGBD Kinect frame (fx = 570.3 px)
// with the Kinect v1 sensor model (axial noise 1.425e-3 z^2, 1/8 px
// disparity steps), the camera `distance_m` from the scene centre, 35 deg
// above the table: the per-pixel geometry and noise of a full frame at a
// quarter of the pixels.
synth::TestSceneOptions FarKinect(double distance_m, std::uint64_t seed) {
  synth::TestSceneOptions o;
  o.intrinsics = CameraIntrinsics::Wrgbd();
  o.width = 320, o.height = 240;
  o.intrinsics.cx_px -= 160, o.intrinsics.cy_px -= 120;
  o.camera_distance_m = distance_m;
  o.elevation_rad = 0.61;
  o.sensor_model = synth::SensorModelOptions();
  o.seed = seed;
  return o;
}

synth::Material Solid(double r, double g, double b) {
  synth::Material m;
  m.albedo = {r, g, b};
  return m;
}

// Three small household proxies side by side on a table, as in a WRGBD
// scene: a soda can, a coffee mug and a cap.
Frame HouseholdScene(const synth::TestSceneOptions& o) {
  synth::Scene s;
  s.id = "far_household";
  s.camera = synth::LookAtCamera(o.intrinsics, o.width, o.height, Eigen::Vector3d::Zero(),
                                 o.camera_distance_m, o.elevation_rad, o.azimuth_rad);
  s.table = synth::TablePrimitive({2.0, 2.0}, {0.0, 0.0}, Solid(0.75, 0.7, 0.6));
  auto put = [&](synth::SceneObject object, double x, double y) {
    object.pose = Eigen::Translation3d(x, y, 0.0) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ());
    object.support = -1;
    s.objects.push_back(std::move(object));
  };
  put(synth::MakeCan(0.033, 0.122, Solid(0.8, 0.2, 0.2)), 0.0, -0.12);
  put(synth::MakeMug(0.04, 0.095, Solid(0.2, 0.4, 0.8)), 0.0, 0.0);
  put(synth::MakeCap(0.075, Solid(0.3, 0.7, 0.3)), 0.02, 0.14);
  return synth::RenderTestScene(s, o);
}

// Objects (ground-truth object labels other than the table's) of at least
// 200 pixels whose pixels lie mostly (>= half) in surfels that lie mostly
// (>= 80 %) inside the object: the object has surfels of its own instead
// of being shattered into fragments and absorbed by the table's surfel.
int ObjectsWithOwnSurfels(const Frame& frame, const LabelImage& surfels,
                          std::string* detail) {
  const LabelImage& objects = *frame.ground_truth.object_labels;
  std::map<Label, std::size_t> object_size, surfel_size;
  std::map<Label, std::map<Label, std::size_t>> overlap;  // object -> surfel
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (surfels[i] != kUnlabeled) ++surfel_size[surfels[i]];
    if (objects[i] != kUnlabeled) ++object_size[objects[i]], ++overlap[objects[i]][surfels[i]];
  }
  int found = 0;
  for (const auto& [object, size] : object_size) {
    if (object == 1 || size < 200) continue;  // 1: the table
    std::size_t own = 0;
    for (const auto& [s, n] : overlap[object]) {
      if (s != kUnlabeled && n >= 0.8 * surfel_size[s]) own += n;
    }
    *detail += "object " + std::to_string(object) + ": " + std::to_string(own) + " of " +
               std::to_string(size) + " px in its own surfels\n";
    if (own >= size / 2) ++found;
  }
  return found;
}

int SegmentAndCount(const Frame& frame, float target_noise_rad, std::string* detail) {
  SurfelOptions options;
  options.normals.target_noise_rad = target_noise_rad;
  SurfelStageOutput out;
  const Status status = SegmentSurfels(frame, options, &out);
  if (!status.ok()) {
    *detail += status.ToString() + "\n";
    return 0;
  }
  *detail += std::to_string(out.two_pass_segments) + " two-pass segments, " +
             std::to_string(out.surfels.size()) + " surfels\n";
  return ObjectsWithOwnSurfels(frame, out.labels, detail);
}

TEST(FarRangeTest, NoiseAdaptiveWindowKeepsTheObjectsSurfelsAtWrgbdRange) {
  const Frame frame = HouseholdScene(FarKinect(1.35, 7));
  std::string metric_only, adaptive;
  EXPECT_EQ(SegmentAndCount(frame, 0.0f, &metric_only), 0) << metric_only;
  EXPECT_EQ(SegmentAndCount(frame, 0.04f, &adaptive), 3) << adaptive;
}

}  // namespace
}  // namespace sg
