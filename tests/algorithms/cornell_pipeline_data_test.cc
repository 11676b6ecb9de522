// The whole method with CornellGraspOptions() on Cornell images: the 30
// real samples of ../shared/data/cornell-sample (skipped without the data)
// and generated Cornell-like scenes (datasets/synthetic, MakeCornellLikeFrame,
// always run). Each image: surfels -> grouping (default options) -> grasps;
// the top grasp (grasps[0]) is scored against the positive rectangles with
// the three Cornell metrics (eval/grasp_metrics.h: 20 px, 30 deg, IoU 25 %),
// also per image-wise fold (eval/grasp_folds.h, 5 folds, seed 0). Numbers
// are printed for the notes; floors a little below the values measured
// when written guard against regressions (paper/method_notes.md, "Sec. 3.3
// on Cornell").
//
// Diagnostics (not asserted): SG_CORNELL_VERBOSE=1 prints each image's
// hypotheses and the grasp stage's message.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/grasping/grasp_selection.h"
#include "algorithms/grouping/surfel_stats.h"
#include "algorithms/pipeline.h"
#include "datasets/cornell.h"
#include "datasets/image_io.h"
#include "datasets/ply_io.h"
#include "datasets/synthetic/generators.h"
#include "datasets/synthetic/random.h"
#include "eval/grasp_folds.h"
#include "eval/grasp_metrics.h"
#include "tests/support/test_data.h"

namespace sg {
namespace {

struct CornellRun {
  int images = 0, with_grasp = 0;
  eval::CornellSummary summary;
  std::vector<eval::CornellSummary> folds;
};

MethodOptions CornellMethod() {
  MethodOptions m;
  m.grasping = CornellGraspOptions();
  return m;
}

// With SG_CORNELL_PNG_DIR set: <id>_surfels.png and <id>_objects.png (labels
// blended with the image; support hypotheses dark) with the positives in
// green and the top grasp in red.
void MaybeWritePngs(const Frame& frame, const PipelineResult& r) {
  const char* dir = std::getenv("SG_CORNELL_PNG_DIR");
  if (dir == nullptr) return;
  std::vector<bool> support(r.segmentation.objects.size() + 1, false);
  for (const ObjectHypothesis& o : r.segmentation.objects)
    support[o.label] = o.is_support;
  for (auto [name, labels] :
       {std::pair{"surfels", &r.segmentation.surfel_labels},
        std::pair{"objects", &r.segmentation.object_labels}}) {
    Frame f = frame;
    for (std::size_t i = 0; i < f.colors.size(); ++i) {
      Rgb8& c = f.colors[i];
      Rgb8 l = LabelColor(labels->data()[i]);
      if (labels == &r.segmentation.object_labels &&
          support[r.segmentation.object_labels.data()[i]]) {
        l = Rgb8{40, 40, 40};
      }
      c = Rgb8{static_cast<std::uint8_t>((c.r + 3 * l.r) / 4),
               static_cast<std::uint8_t>((c.g + 3 * l.g) / 4),
               static_cast<std::uint8_t>((c.b + 3 * l.b) / 4)};
    }
    auto quad = [&f](const std::array<Eigen::Vector2f, 4>& q, Rgb8 colour) {
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2f a = q[k], b = q[(k + 1) % 4];
        const int n = 1 + static_cast<int>((b - a).norm());
        for (int t = 0; t <= n; ++t) {
          const Eigen::Vector2f p = a + (b - a) * (float(t) / n);
          const int u = static_cast<int>(std::lround(p.x()));
          const int v = static_cast<int>(std::lround(p.y()));
          if (u >= 0 && v >= 0 && u < f.width && v < f.height)
            f.colors[static_cast<std::size_t>(v) * f.width + u] = colour;
        }
      }
    };
    for (const GraspRectangle& g : frame.ground_truth.positive_grasps)
      quad(g.corners_px, Rgb8{0, 255, 0});
    if (!r.grasps.empty()) quad(r.grasps.front().rect_px, Rgb8{255, 0, 0});
    EXPECT_TRUE(
        WriteRgbPng(std::string(dir) + "/" + f.id + "_" + name + ".png", f)
            .ok());
  }
}

// SG_CORNELL_VERBOSE: the surfels (other than the table-sized ones) whose
// centroid pixel lies inside the bounding box of the positive rectangles
// (the object), their hypothesis and the convexity decisions on their edges.
void PrintObjectSurfels(const Frame& frame, const PipelineResult& r) {
  float u0 = 1e9f, v0 = 1e9f, u1 = -1e9f, v1 = -1e9f;
  for (const GraspRectangle& g : frame.ground_truth.positive_grasps) {
    for (const Eigen::Vector2f& c : g.corners_px) {
      u0 = std::min(u0, c.x());
      u1 = std::max(u1, c.x());
      v0 = std::min(v0, c.y());
      v1 = std::max(v1, c.y());
    }
  }
  const GroupingOptions options;
  std::vector<SurfelGeometry> geometry;
  ASSERT_TRUE(GatherSurfelGeometry(frame, r.segmentation.surfel_labels,
                                   r.segmentation.surfels,
                                   options.max_points_per_surfel, &geometry)
                  .ok());
  AdjacencyGraph graph;
  ASSERT_TRUE(BuildAdjacencyGraph(frame, r.segmentation.surfel_labels,
                                  options.adjacency, &graph)
                  .ok());
  std::vector<int> index_of(r.segmentation.surfel_labels.MaxLabel() + 1, -1);
  for (std::size_t k = 0; k < geometry.size(); ++k)
    index_of[geometry[k].id] = static_cast<int>(k);
  for (const Surfel& s : r.segmentation.surfels) {
    if (s.pixels.size() > 100000) continue;
    Eigen::Vector2f uv(0, 0);
    for (std::uint32_t i : s.pixels)
      uv += Eigen::Vector2f(i % frame.width, i / frame.width);
    uv /= std::max<std::size_t>(1, s.pixels.size());
    if (uv.x() < u0 || uv.x() > u1 || uv.y() < v0 || uv.y() > v1) continue;
    const Label object = r.segmentation.object_labels.data()[s.pixels[0]];
    std::printf("  object surfel %d: %zu px, object %d\n", s.id,
                s.pixels.size(), object);
    for (const AdjacencyEdge& e : graph.edges) {
      if (e.a != s.id && e.b != s.id) continue;
      const SurfelGeometry& a = geometry[index_of[e.a]];
      const SurfelGeometry& b = geometry[index_of[e.b]];
      std::vector<Eigen::Vector3f> contacts;
      for (std::uint32_t i : e.contact_pixels)
        contacts.push_back(frame.points[i]);
      const ConvexityResult c =
          TestConvexity(a, b, contacts, options.convexity);
      std::printf(
          "    edge %d(%zu) - %d(%zu): %s, %d lines, max d_p %.1f mm, "
          "%zu contacts, rms %.1f / %.1f mm\n",
          e.a, a.valid_point_count, e.b, b.valid_point_count,
          ShapeRelationName(c.relation), c.lines_tested, 1e3f * c.max_dp_m,
          e.contact_pixels.size(), 1e3f * a.plane_rms_m, 1e3f * b.plane_rms_m);
    }
  }
}

void MaybePrint(const Frame& frame, const PipelineResult& r,
                const eval::CornellGraspScore& score) {
  if (std::getenv("SG_CORNELL_VERBOSE") == nullptr) return;
  std::printf(
      "%s: %zu grasps, centre dist %.1f px, point %d orient %d rect "
      "%d\n",
      frame.id.c_str(), r.grasps.size(), score.center_distance_px,
      score.point_correct, score.orientation_correct, score.rectangle_correct);
  if (!r.grasps.empty()) {
    const GraspRectangle top = eval::ToGraspRectangle(r.grasps.front());
    const Eigen::Vector2f c = top.Center();
    std::printf(
        "  top grasp: object %d surfel %d centre %.0f,%.0f angle %.0f deg "
        "opening %.0f px finger %.0f px width %.1f mm best IoU %.2f\n",
        r.grasps.front().object, r.grasps.front().surfel, c.x(), c.y(),
        top.AngleRad() * 57.29578f, top.OpeningPx(), top.FingerPx(),
        1e3f * r.grasps.front().width_m, score.best_iou);
    if (score.nearest_positive >= 0) {
      const GraspRectangle& p =
          frame.ground_truth.positive_grasps[score.nearest_positive];
      std::printf(
          "  nearest positive: centre %.0f,%.0f angle %.0f deg opening %.0f "
          "px finger %.0f px\n",
          p.Center().x(), p.Center().y(), p.AngleRad() * 57.29578f,
          p.OpeningPx(), p.FingerPx());
    }
  }
  for (const ObjectHypothesis& o : r.segmentation.objects) {
    std::printf(
        "  object %d support %d surfels %zu pixels %zu box %d,%d-%d,%d\n",
        o.label, o.is_support, o.surfels.size(), o.pixel_count, o.min_u_px,
        o.min_v_px, o.max_u_px, o.max_v_px);
  }
  std::printf("  %s\n  %s\n", r.segmentation.message.c_str(),
              r.grasp_message.c_str());
  PrintObjectSurfels(frame, r);
}

// Runs the method on each frame `next` yields and scores the top grasp.
template <typename NextFrame>
CornellRun RunCornell(int n, NextFrame next, const MethodOptions& options) {
  CornellRun run;
  std::vector<eval::CornellGraspScore> scores;
  for (int i = 0; i < n; ++i) {
    Frame frame;
    if (!next(i, &frame)) continue;
    PipelineResult r;
    const Status s = SurfelGraspPipeline().Run(frame, options, &r);
    EXPECT_TRUE(s.ok()) << frame.id << ": " << s.ToString();
    std::optional<GraspRectangle> top;
    if (s.ok() && !r.grasps.empty()) {
      top = eval::ToGraspRectangle(r.grasps.front());
      ++run.with_grasp;
    }
    eval::CornellGraspScore score;
    EXPECT_TRUE(eval::ScoreCornellGrasp(top, frame.ground_truth.positive_grasps,
                                        {}, &score)
                    .ok())
        << frame.id;
    MaybePrint(frame, r, score);
    MaybeWritePngs(frame, r);
    scores.push_back(score);
  }
  run.images = static_cast<int>(scores.size());
  EXPECT_TRUE(eval::SummarizeCornellScores(scores, &run.summary).ok());
  std::vector<int> fold_of;
  if (eval::MakeImageWiseFolds(scores.size(), 5, 0, &fold_of).ok()) {
    EXPECT_TRUE(
        eval::SummarizeCornellFolds(scores, fold_of, 5, &run.folds).ok());
  }
  return run;
}

void Print(const char* what, const CornellRun& r) {
  std::printf(
      "cornell-pipeline | %s | %d/%d with a grasp | point %.1f %% | "
      "orientation %.1f %% | rectangle %.1f %%\n",
      what, r.with_grasp, r.images, 100 * r.summary.point_accuracy,
      100 * r.summary.orientation_accuracy, 100 * r.summary.rectangle_accuracy);
  std::vector<double> p, o, q;
  for (const eval::CornellSummary& f : r.folds) {
    p.push_back(100 * f.point_accuracy);
    o.push_back(100 * f.orientation_accuracy);
    q.push_back(100 * f.rectangle_accuracy);
  }
  auto mean_std = [](const std::vector<double>& v, double* m, double* s) {
    *m = *s = 0.0;
    if (v.empty()) return;
    for (double x : v) *m += x;
    *m /= v.size();
    for (double x : v) *s += (x - *m) * (x - *m);
    *s = v.size() > 1 ? std::sqrt(*s / (v.size() - 1)) : 0.0;
  };
  double pm, ps, om, os, qm, qs;
  mean_std(p, &pm, &ps);
  mean_std(o, &om, &os);
  mean_std(q, &qm, &qs);
  std::printf(
      "cornell-pipeline | %s | 5 image-wise folds: point %.1f +- %.1f "
      "| orientation %.1f +- %.1f | rectangle %.1f +- %.1f\n",
      what, pm, ps, om, os, qm, qs);
}

// Floors: measured when written (30/30 with a grasp; point 66.7 %,
// orientation 46.7 %, rectangle 36.7 %) minus ~2 images.
constexpr double kRealFloorPoint = 0.60;
constexpr double kRealFloorOrientation = 0.40;
constexpr double kRealFloorRectangle = 0.30;

TEST(CornellPipelineDataTest, RealCornellSample) {
  SG_REQUIRE_SHARED_DATA(data);
  std::unique_ptr<DatasetReader> reader;
  ASSERT_TRUE(
      OpenCornellDataset((data / "cornell-sample").string(), {}, &reader).ok());
  ASSERT_EQ(reader->size(), 30u);
  const CornellRun r = RunCornell(
      30,
      [&](int i, Frame* f) {
        const Status s = reader->Read(i, f);
        EXPECT_TRUE(s.ok()) << s.ToString();
        return s.ok();
      },
      CornellMethod());
  Print("cornell-sample (30 real)", r);
  EXPECT_EQ(r.images, 30);
  EXPECT_GE(r.summary.point_accuracy, kRealFloorPoint);
  EXPECT_GE(r.summary.orientation_accuracy, kRealFloorOrientation);
  EXPECT_GE(r.summary.rectangle_accuracy, kRealFloorRectangle);
}

// The colour protrusion test (protrusion_colour_lab 10, the surfelgrasp-
// colour row of table3_cornell.yaml) on pcd0108, where it changes the top
// grasp: the pipeline hands the surfel stage's Lab to the grasp stage, and
// its grasps equal those of the grasp stage converting the colours itself
// (the pipeline's segmentation, SelectGrasps without features).
TEST(CornellPipelineDataTest, ColourTestSameGraspsWithTheSurfelStagesLab) {
  SG_REQUIRE_SHARED_DATA(data);
  std::unique_ptr<DatasetReader> reader;
  ASSERT_TRUE(
      OpenCornellDataset((data / "cornell-sample").string(), {}, &reader).ok());
  Frame frame;
  ASSERT_TRUE(reader->Read(8, &frame).ok());
  ASSERT_EQ(frame.id.substr(0, 7), "pcd0108");
  MethodOptions colour = CornellMethod();
  colour.grasping.protrusion_colour_lab = 10.0f;
  PipelineResult piped;
  ASSERT_TRUE(SurfelGraspPipeline().Run(frame, colour, &piped).ok());
  std::vector<Grasp> converted, plain;
  GraspSelectionStats stats;
  ASSERT_TRUE(SelectGrasps(frame, piped.segmentation, colour.grasping,
                           &converted, &stats)
                  .ok());
  ASSERT_TRUE(SelectGrasps(frame, piped.segmentation, CornellGraspOptions(),
                           &plain, &stats)
                  .ok());
  ASSERT_FALSE(piped.grasps.empty());
  ASSERT_EQ(piped.grasps.size(), converted.size());
  for (std::size_t k = 0; k < converted.size(); ++k) {
    EXPECT_EQ(piped.grasps[k].p_g, converted[k].p_g) << k;
    EXPECT_EQ(piped.grasps[k].q_g, converted[k].q_g) << k;
    EXPECT_EQ(piped.grasps[k].score, converted[k].score) << k;
  }
  ASSERT_FALSE(plain.empty());
  EXPECT_NE(plain.front().p_g, piped.grasps.front().p_g);  // colour matters
}

constexpr int kGeneratedImages = 20;
// Measured 70 / 50 / 50 % (18 of 20 with a grasp); floors ~2 images below.
constexpr double kGeneratedFloorPoint = 0.60;
constexpr double kGeneratedFloorOrientation = 0.40;
constexpr double kGeneratedFloorRectangle = 0.40;

TEST(CornellPipelineDataTest, GeneratedCornellLikeScenes) {
  const CornellRun r = RunCornell(
      kGeneratedImages,
      [](int i, Frame* f) {
        const Status s = synth::MakeCornellLikeFrame(
            synth::CornellSamplerOptions(), synth::SensorModelOptions(),
            synth::GripperOptions(), synth::MixSeed(2014, i), f);
        EXPECT_TRUE(s.ok()) << s.ToString();
        return s.ok();
      },
      CornellMethod());
  Print("generated Cornell-like (seed 2014)", r);
  EXPECT_EQ(r.images, kGeneratedImages);
  EXPECT_GE(r.summary.point_accuracy, kGeneratedFloorPoint);
  EXPECT_GE(r.summary.orientation_accuracy, kGeneratedFloorOrientation);
  EXPECT_GE(r.summary.rectangle_accuracy, kGeneratedFloorRectangle);
}

}  // namespace
}  // namespace sg
