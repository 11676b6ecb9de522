#include "algorithms/surfels/ceres_refiner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "datasets/synthetic/test_scenes.h"

namespace sg {
namespace {

using ::testing::HasSubstr;

// A generated box seen face-on on a table (datasets/synthetic), its
// features, and the true partition: the visible patches numbered 1..K.
struct CeresBoxFixture {
  Frame frame;
  NormalImage normals;
  PointFeatures features;
  SurfelOptions options;
  LabelImage truth;
  Label table = 0, front = 0;  // the table and the face that stands on it

  CeresBoxFixture() {
    options.refinement.method = RefinementMethod::kCeres;
    frame = synth::MakeBoxOnTable(synth::BoxView::kFaceOn);
    SG_CHECK(EstimateOrganizedNormals(frame, options.normals, &normals).ok());
    SG_CHECK(ComputePointFeatures(frame, normals, options.sigma_px, &features).ok());
    const LabelImage& patches = *frame.ground_truth.patch_labels;
    truth = LabelImage(frame.width, frame.height);
    std::map<Label, Label> ids;
    for (std::size_t i = 0; i < patches.size(); ++i) {
      if (!features.valid[i] || patches[i] == kUnlabeled) continue;
      auto it = ids.emplace(patches[i], static_cast<Label>(ids.size() + 1)).first;
      truth[i] = it->second;
    }
    table = ids.at(synth::kTablePatchLabel);
    // The face directly above the table in the image centre column.
    const int u = frame.width / 2;
    for (int v = frame.height - 1; v > 0 && front == 0; --v) {
      if (truth.at(u, v) == table && truth.at(u, v - 1) != table &&
          truth.at(u, v - 1) != kUnlabeled) {
        front = truth.at(u, v - 1);
      }
    }
    SG_CHECK(front != 0);
  }

  // The truth with the `from` label pushed `rows` pixels down (rows > 0)
  // into `into`, or up (rows < 0), along their common border.
  LabelImage Misplaced(Label from, Label into, int rows) const {
    LabelImage l = truth;
    const int step = rows > 0 ? 1 : -1;
    for (int v = 0; v < frame.height; ++v) {
      for (int u = 0; u < frame.width; ++u) {
        if (truth.at(u, v) != from) continue;
        for (int k = 1; k <= std::abs(rows); ++k) {
          const int vv = v + k * step;
          if (vv >= 0 && vv < frame.height && truth.at(u, vv) == into) l.at(u, vv) = from;
        }
      }
    }
    return l;
  }

  // Pixels where l differs from the truth farther than `px` (Chebyshev)
  // from any pixel of another true label.
  std::size_t WrongBeyond(const LabelImage& l, int px) const {
    std::size_t n = 0;
    for (int v = 0; v < frame.height; ++v) {
      for (int u = 0; u < frame.width; ++u) {
        const Label t = truth.at(u, v);
        if (l.at(u, v) == t) continue;
        bool near = false;
        for (int dv = -px; dv <= px && !near; ++dv) {
          for (int du = -px; du <= px && !near; ++du) {
            const int uu = u + du, vv = v + dv;
            if (uu < 0 || vv < 0 || uu >= frame.width || vv >= frame.height) continue;
            const Label o = truth.at(uu, vv);
            near = o != kUnlabeled && o != t;
          }
        }
        n += !near;
      }
    }
    return n;
  }

  RefinementInput Input() const { return {&frame, &normals, &features, &options}; }

  void ExpectValidPartition(const LabelImage& l) const {
    const Label k = truth.MaxLabel();
    for (std::size_t i = 0; i < l.size(); ++i) {
      if (!features.valid[i]) {
        ASSERT_EQ(l[i], kUnlabeled) << i;
      } else {
        ASSERT_GE(l[i], 1) << i;
        ASSERT_LE(l[i], k) << i;
      }
    }
  }
};

class CeresRefinerRecovery : public ::testing::TestWithParam<int> {};

// The boundary between the front face and the table misplaced by 5 rows,
// into the table (+5) or into the face (-5), comes back to within 2 px.
TEST_P(CeresRefinerRecovery, RecoversAMisplacedBoundaryWithinTwoPixels) {
  const CeresBoxFixture fx;
  const int rows = GetParam();
  const LabelImage misplaced = rows > 0 ? fx.Misplaced(fx.front, fx.table, rows)
                                        : fx.Misplaced(fx.table, fx.front, rows);
  ASSERT_GT(fx.WrongBeyond(misplaced, 2), 200u);  // 3 rows of an ~90 px edge
  LabelImage labels = misplaced;
  CeresRefiner refiner;
  RefinementSummary summary;
  int calls = 0;
  ASSERT_TRUE(refiner
                  .Refine(fx.Input(), &labels, &summary,
                          [&](const RefinementIteration& it) {
                            EXPECT_EQ(it.iteration, ++calls);
                            EXPECT_EQ(it.labels, &labels);
                            return true;
                          })
                  .ok());
  EXPECT_EQ(summary.refiner, "ceres");
  EXPECT_EQ(fx.WrongBeyond(labels, 2), 0u) << summary.termination;
  EXPECT_GE(summary.iterations, 1);
  EXPECT_EQ(static_cast<int>(summary.cost_history.size()), summary.iterations);
  for (const double e : summary.cost_history) EXPECT_GT(e, 0.0);
  EXPECT_TRUE(summary.diagnostics.empty()) << summary.diagnostics.front();
  fx.ExpectValidPartition(labels);
}

INSTANTIATE_TEST_SUITE_P(BothDirections, CeresRefinerRecovery, ::testing::Values(5, -5));

// Later rounds restricted to the last round's changes (the default) or
// started from the whole boundary: both recover the boundary, and the
// restricted sweeps examine no more points after round 1.
TEST(CeresRefinerTest, RestrictedLaterRoundsRecoverTheBoundaryToo) {
  CeresBoxFixture fx;
  const LabelImage misplaced = fx.Misplaced(fx.front, fx.table, 5);
  std::vector<std::size_t> examined[2];
  for (const bool restrict : {true, false}) {
    fx.options.refinement.ceres.restrict_later_rounds = restrict;
    LabelImage labels = misplaced;
    CeresRefiner refiner;
    RefinementSummary summary;
    ASSERT_TRUE(refiner
                    .Refine(fx.Input(), &labels, &summary,
                            [&](const RefinementIteration& it) {
                              examined[restrict].push_back(it.boundary_points);
                              return true;
                            })
                    .ok());
    EXPECT_EQ(fx.WrongBeyond(labels, 2), 0u) << restrict << " " << summary.termination;
  }
  ASSERT_GE(examined[1].size(), 2u);
  ASSERT_GE(examined[0].size(), 2u);
  EXPECT_EQ(examined[1][0], examined[0][0]);
  EXPECT_LE(examined[1][1], examined[0][1]);
}

TEST(CeresRefinerTest, FittedPlanesMatchTheGeneratorsPlanesWithinOneDegree) {
  const CeresBoxFixture fx;
  LabelImage labels = fx.Misplaced(fx.front, fx.table, 3);
  CeresRefiner refiner;
  RefinementSummary summary;
  ASSERT_TRUE(refiner.Refine(fx.Input(), &labels, &summary, {}).ok());
  const std::vector<SurfaceModel>& models = refiner.models();
  ASSERT_EQ(models.size(), static_cast<std::size_t>(fx.truth.MaxLabel()) + 1);
  int checked = 0;
  for (Label k = 1; k <= fx.truth.MaxLabel(); ++k) {
    // The true normal of the patch at one of its pixels.
    Eigen::Vector3f truth_normal = Eigen::Vector3f::Zero();
    std::size_t size = 0;
    for (std::size_t i = 0; i < fx.truth.size(); ++i) {
      if (fx.truth[i] != k) continue;
      if (size++ == 0) truth_normal = fx.frame.ground_truth.normals[i];
    }
    if (size < 500) continue;
    ASSERT_EQ(models[k].kind, SurfaceKind::kPlane) << "surfel " << k;
    const double cos = models[k].normal.cast<float>().dot(truth_normal);
    EXPECT_GT(cos, std::cos(1.0 * M_PI / 180.0)) << "surfel " << k;
    ++checked;
  }
  EXPECT_GE(checked, 3);  // table, front and top faces
}

TEST(CeresRefinerTest, ReportsFailedSolvesAndFreezesTheirSurfels) {
  CeresBoxFixture fx;
  LabelImage labels = fx.Misplaced(fx.front, fx.table, 3);
  // A 3 x 3 surfel inside the table: too few points to fit.
  const Label tiny = static_cast<Label>(fx.truth.MaxLabel() + 1);
  int tu = -1, tv = -1;
  for (int v = fx.frame.height - 10; v > 10 && tu < 0; --v) {
    if (fx.truth.at(100, v) == fx.table) tu = 100, tv = v;
  }
  ASSERT_GE(tu, 0);
  for (int dv = -1; dv <= 1; ++dv)
    for (int du = -1; du <= 1; ++du) labels.at(tu + du, tv + dv) = tiny;
  // One solver iteration is too few for the misplaced surfels' robust fits.
  fx.options.refinement.ceres.max_solver_iterations = 1;
  CeresRefiner refiner;
  RefinementSummary summary;
  ASSERT_TRUE(refiner.Refine(fx.Input(), &labels, &summary, {}).ok());
  ASSERT_FALSE(summary.diagnostics.empty());
  bool too_few = false, no_convergence = false;
  for (const std::string& d : summary.diagnostics) {
    too_few |= d.find("surfel " + std::to_string(tiny) + " (9 points): too few points") !=
               std::string::npos;
    no_convergence |= d.find("no convergence") != std::string::npos;
  }
  EXPECT_TRUE(too_few) << summary.diagnostics.front();
  EXPECT_TRUE(no_convergence) << summary.diagnostics.back();
  for (int dv = -1; dv <= 1; ++dv)
    for (int du = -1; du <= 1; ++du) EXPECT_EQ(labels.at(tu + du, tv + dv), tiny);
  EXPECT_EQ(refiner.models()[tiny].kind, SurfaceKind::kNone);
}

// The inlier bound (refinement.ceres.inlier_residual) decides which moves
// are allowed: far below the sensor noise, few points fit another surface
// and the misplaced boundary is not recovered (it is with the default, 3).
TEST(CeresRefinerTest, APointMovesOnlyToASurfaceItFits) {
  CeresBoxFixture fx;
  const LabelImage misplaced = fx.Misplaced(fx.front, fx.table, 4);
  fx.options.refinement.ceres.inlier_residual = 0.05f;
  LabelImage labels = misplaced;
  CeresRefiner refiner;
  RefinementSummary summary;
  ASSERT_TRUE(refiner.Refine(fx.Input(), &labels, &summary, {}).ok());
  EXPECT_GT(fx.WrongBeyond(labels, 2), 50u) << summary.termination;
  fx.ExpectValidPartition(labels);
}

TEST(CeresRefinerTest, DeterministicAndStopsWhenNothingMoves) {
  const CeresBoxFixture fx;
  LabelImage a = fx.Misplaced(fx.table, fx.front, -4), b = a;
  RefinementSummary sa, sb;
  CeresRefiner ra, rb;
  ASSERT_TRUE(ra.Refine(fx.Input(), &a, &sa, {}).ok());
  ASSERT_TRUE(rb.Refine(fx.Input(), &b, &sb, {}).ok());
  EXPECT_EQ(a.data(), b.data());
  EXPECT_EQ(sa.cost_history, sb.cost_history);
  EXPECT_EQ(sa.termination, sb.termination);
  // Refining the result again moves (almost) nothing.
  LabelImage c = a;
  RefinementSummary sc;
  ASSERT_TRUE(ra.Refine(fx.Input(), &c, &sc, {}).ok());
  std::size_t changed = 0;
  for (std::size_t i = 0; i < a.size(); ++i) changed += a[i] != c[i];
  EXPECT_LT(changed, 200u) << sc.termination;
}

TEST(CeresRefinerTest, ObserverStopsAndBadInputIsRejected) {
  CeresBoxFixture fx;
  LabelImage labels = fx.Misplaced(fx.front, fx.table, 4);
  CeresRefiner refiner;
  RefinementSummary summary;
  ASSERT_TRUE(
      refiner.Refine(fx.Input(), &labels, &summary, [](const RefinementIteration&) { return false; })
          .ok());
  EXPECT_EQ(summary.iterations, 1);
  EXPECT_EQ(summary.termination, "stopped by the observer");
  fx.ExpectValidPartition(labels);
  // A labelled pixel without a valid normal.
  LabelImage bad = fx.truth;
  std::size_t i = 0;
  while (bad[i] == kUnlabeled) ++i;
  fx.features.valid[i] = 0;
  Status s = refiner.Refine(fx.Input(), &bad, &summary, {});
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("no valid normal"));
  fx.features.valid[i] = 1;
  fx.options.refinement.ceres.min_fit_points = 3;
  LabelImage ok = fx.truth;
  s = refiner.Refine(fx.Input(), &ok, &summary, {});
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("min_fit_points"));
}

}  // namespace
}  // namespace sg
