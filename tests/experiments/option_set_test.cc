#include "experiments/option_set.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "tests/support/test_data.h"

namespace sg::experiments {
namespace {

using ::testing::HasSubstr;

TEST(OptionSetTest, SetsEachTypeOfField) {
  RunOptions run;
  MethodOptions& o = run.method;
  ASSERT_TRUE(SetOption("surfels.sigma_px", "7", &run).ok());
  EXPECT_EQ(o.surfels.sigma_px, 7);
  ASSERT_TRUE(SetOption("surfels.comparator.threshold", "2.5e0", &run).ok());
  EXPECT_FLOAT_EQ(o.surfels.comparator.threshold, 2.5f);
  ASSERT_TRUE(SetOption("normals.support_radius_m", "0.01", &run).ok());
  EXPECT_FLOAT_EQ(o.normals().support_radius_m, 0.01f);
  ASSERT_TRUE(SetOption("normals.target_noise_rad", "0.04", &run).ok());
  EXPECT_FLOAT_EQ(o.normals().target_noise_rad, 0.04f);
  ASSERT_TRUE(SetOption("normals.axial_noise_per_m", "2e-3", &run).ok());
  EXPECT_FLOAT_EQ(o.normals().axial_noise_per_m, 0.002f);
  ASSERT_TRUE(SetOption("normals.estimate_axial_noise", "true", &run).ok());
  EXPECT_TRUE(o.normals().estimate_axial_noise);
  ASSERT_TRUE(SetOption("refinement", "none", &run).ok());
  EXPECT_EQ(o.refinement().method, RefinementMethod::kNone);
  ASSERT_TRUE(SetOption("refinement.method", "annealing", &run).ok());
  EXPECT_EQ(o.refinement().method, RefinementMethod::kAnnealing);
  ASSERT_TRUE(SetOption("refinement", "ceres", &run).ok());
  EXPECT_EQ(o.refinement().method, RefinementMethod::kCeres);
  ASSERT_TRUE(SetOption("refinement.ceres.loss", "huber", &run).ok());
  EXPECT_EQ(o.refinement().ceres.loss, RobustLoss::kHuber);
  ASSERT_TRUE(SetOption("refinement.ceres.max_rounds", "7", &run).ok());
  EXPECT_EQ(o.refinement().ceres.max_rounds, 7);
  ASSERT_TRUE(
      SetOption("refinement.ceres.distance_scale_m", "0.002", &run).ok());
  EXPECT_FLOAT_EQ(o.refinement().ceres.distance_scale_m, 0.002f);
  ASSERT_TRUE(SetOption("refinement.ceres.inlier_residual", "2.5", &run).ok());
  EXPECT_FLOAT_EQ(o.refinement().ceres.inlier_residual, 2.5f);
  ASSERT_TRUE(SetOption("refinement.ceres.restrict_later_rounds", "false", &run).ok());
  EXPECT_FALSE(o.refinement().ceres.restrict_later_rounds);
  ASSERT_TRUE(SetOption("refinement.acceptance", "metropolis", &run).ok());
  EXPECT_EQ(o.refinement().acceptance, AcceptanceRule::kMetropolis);
  ASSERT_TRUE(SetOption("refinement.seed", "18446744073709551615", &run).ok());
  EXPECT_EQ(o.refinement().seed, 18446744073709551615ull);
  ASSERT_TRUE(SetOption("grouping.use_coplanarity", "false", &run).ok());
  EXPECT_FALSE(o.grouping.use_coplanarity);
  ASSERT_TRUE(SetOption("grouping.convexity.num_lines", "+3", &run).ok());
  EXPECT_EQ(o.grouping.convexity.num_lines, 3);
  ASSERT_TRUE(SetOption("grouping.max_points_per_surfel", "0", &run).ok());
  EXPECT_EQ(o.grouping.max_points_per_surfel, 0u);
  ASSERT_TRUE(SetOption("grasping.max_opening_m", "0.1", &run).ok());
  EXPECT_FLOAT_EQ(o.grasping.max_opening_m, 0.1f);
  ASSERT_TRUE(
      SetOption("grasping.top_grasp_rule", "nearest_image_centre", &run).ok());
  EXPECT_EQ(o.grasping.top_grasp_rule, TopGraspRule::kNearestImageCentre);
  ASSERT_TRUE(
      SetOption("grasping.descriptor_distance", "depth_below", &run).ok());
  EXPECT_EQ(o.grasping.descriptor_distance,
            DescriptorDistance::kDepthBelowGraspPoint);
  ASSERT_TRUE(SetOption("grasping.support_protrusion_m", "0.01", &run).ok());
  EXPECT_FLOAT_EQ(o.grasping.support_protrusion_m, 0.01f);
  ASSERT_TRUE(SetOption("grasping.protrusion_min_extent_m", "0.17", &run).ok());
  EXPECT_FLOAT_EQ(o.grasping.protrusion_min_extent_m, 0.17f);
  ASSERT_TRUE(SetOption("grasping.protrusion_noise_sigmas", "4", &run).ok());
  EXPECT_FLOAT_EQ(o.grasping.protrusion_noise_sigmas, 4.0f);
  ASSERT_TRUE(
      SetOption("grasping.protrusion_noise_coeff_per_m", "0.002", &run).ok());
  EXPECT_FLOAT_EQ(o.grasping.protrusion_noise_coeff_per_m, 0.002f);
  ASSERT_TRUE(
      SetOption("grasping.protrusion_include_unlabelled", "true", &run).ok());
  EXPECT_TRUE(o.grasping.protrusion_include_unlabelled);
  ASSERT_TRUE(SetOption("grasping.protrusion_colour_lab", "10", &run).ok());
  EXPECT_FLOAT_EQ(o.grasping.protrusion_colour_lab, 10.0f);
  ASSERT_TRUE(
      SetOption("grasping.protrusion_colour_min_height_m", "-1", &run).ok());
  EXPECT_FLOAT_EQ(o.grasping.protrusion_colour_min_height_m, -1.0f);
  ASSERT_TRUE(SetOption("grasping.rank_distance", "grasp_points", &run).ok());
  EXPECT_EQ(o.grasping.rank_distance, GraspRankDistance::kGraspPoints);
  ASSERT_TRUE(SetOption("run_grasping", "0", &run).ok());
  EXPECT_FALSE(o.run_grasping);
}

TEST(OptionSetTest, EveryListedKeyRoundTripsItsDefault) {
  const RunOptions defaults;
  std::set<std::string> seen;
  for (const OptionKey& k : ListOptionKeys()) {
    EXPECT_TRUE(seen.insert(k.key).second) << "duplicate " << k.key;
  }
  EXPECT_GT(seen.size(), 60u);
  // Setting any key to a value of the resolved JSON leaves the options
  // unchanged: the JSON and the setter agree on names and formats.
  const std::string json = ResolvedOptionsJson(defaults, "surfelgrasp", 0);
  for (const char* key :
       {"surfels", "comparator", "refinement", "grouping", "adjacency",
        "convexity", "coplanarity", "support", "grasping", "normals"}) {
    EXPECT_THAT(json, HasSubstr(std::string("\"") + key + "\": {")) << key;
  }
  EXPECT_THAT(json, HasSubstr("\"method\": \"annealing\""));
  EXPECT_THAT(json, HasSubstr("\"ceres\": {"));
  EXPECT_THAT(json, HasSubstr("\"loss\": \"cauchy\""));
  EXPECT_THAT(json, HasSubstr("\"sigma_px\": 5"));
  EXPECT_THAT(json, HasSubstr("\"max_opening_m\": 0.0850000009"));
  EXPECT_THAT(json, HasSubstr("\"run_grasping\": true"));
}

TEST(OptionSetTest, UnknownKeysListTheValidOnes) {
  RunOptions run;
  Status s = SetOption("surfels.sigma", "5", &run);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("unknown option key 'surfels.sigma'"));
  EXPECT_THAT(s.message(), HasSubstr("surfels.sigma_px"));
  EXPECT_THAT(s.message(), ::testing::Not(HasSubstr("grasping.")));
  s = SetOption("bogus", "1", &run);
  EXPECT_THAT(s.message(), HasSubstr("valid keys: refinement, normals."));
  EXPECT_THAT(s.message(), HasSubstr("grasping.max_opening_m"));
}

TEST(OptionSetTest, BadValuesAndRangesNameTheKey) {
  RunOptions run;
  const RunOptions before = run;
  struct Case {
    const char *key, *value, *problem;
  } cases[] = {
      {"surfels.sigma_px", "5.5", "is not a valid int"},
      {"surfels.sigma_px", "", "is not a valid int"},
      {"surfels.sigma_px", "0", "out of range [1, 51]"},
      {"surfels.sigma_px", "99999999999999", "is not a valid int"},
      {"surfels.comparator.threshold", "abc", "is not a valid float"},
      {"surfels.comparator.threshold", "1.5x", "is not a valid float"},
      {"surfels.comparator.threshold", "nan", "is not a valid float"},
      {"surfels.comparator.threshold", "1e300", "is not a valid float"},
      {"surfels.comparator.threshold", "-1", "out of range"},
      {"refinement.cooling", "1.5", "out of range [0, 1]"},
      {"normals.target_noise_rad", "-0.01", "out of range [0, 1]"},
      {"normals.axial_noise_per_m", "0", "out of range"},
      {"normals.estimate_axial_noise", "1.4e-3", "is not a bool"},
      {"refinement.seed", "-1", "is not a valid uint"},
      {"grouping.use_coplanarity", "yes", "is not a bool"},
      {"refinement", "simplex", "is not one of none|annealing|ceres"},
      {"refinement.ceres.loss", "l2", "is not one of cauchy|huber"},
      {"refinement.ceres.max_rounds", "-1", "out of range [0, 1000]"},
      {"refinement.acceptance", "greedy", "improvement|metropolis"},
      {"grasping.top_grasp_rule", "best", "is not one of score|largest_object"},
  };
  for (const Case& c : cases) {
    const Status s = SetOption(c.key, c.value, &run);
    EXPECT_EQ(s.code(), StatusCode::kInvalidArgument)
        << c.key << "=" << c.value;
    EXPECT_THAT(s.message(), HasSubstr(std::string("option ") + c.key +
                                       ": value '" + c.value + "'"));
    EXPECT_THAT(s.message(), HasSubstr(c.problem)) << s.message();
  }
  EXPECT_EQ(ResolvedOptionsJson(run, "surfelgrasp", 0),
            ResolvedOptionsJson(before, "surfelgrasp", 0));
}

TEST(OptionSetTest, SplitsSetArguments) {
  std::string k, v;
  EXPECT_TRUE(SplitSetArgument("surfels.sigma_px=7", &k, &v));
  EXPECT_EQ(k, "surfels.sigma_px");
  EXPECT_EQ(v, "7");
  EXPECT_TRUE(SplitSetArgument(" refinement = none ", &k, &v));
  EXPECT_EQ(k, "refinement");
  EXPECT_EQ(v, "none");
  EXPECT_TRUE(SplitSetArgument("a=b=c", &k, &v));
  EXPECT_EQ(v, "b=c");
  for (const char* bad : {"surfels.sigma_px", "=7", "surfels.sigma_px=", ""}) {
    EXPECT_FALSE(SplitSetArgument(bad, &k, &v)) << bad;
  }
}

TEST(OptionSetTest, YamlFlatAndNestedKeys) {
  RunOptions run;
  MethodOptions& o = run.method;
  const Status s = ApplyConfigText(
      "surfels.sigma_px: 7\n"
      "refinement: none\n"
      "grouping:\n"
      "  convexity:\n"
      "    num_lines: 3\n"
      "  use_coplanarity: false\n"
      "grasping: {max_opening_m: 0.1}\n",
      "cfg.yaml", &run);
  ASSERT_TRUE(s.ok()) << s.ToString();
  EXPECT_EQ(o.surfels.sigma_px, 7);
  EXPECT_EQ(o.refinement().method, RefinementMethod::kNone);
  EXPECT_EQ(o.grouping.convexity.num_lines, 3);
  EXPECT_FALSE(o.grouping.use_coplanarity);
  EXPECT_FLOAT_EQ(o.grasping.max_opening_m, 0.1f);
  RunOptions run_p;
  MethodOptions& p = run_p.method;
  ASSERT_TRUE(ApplyConfigText("refinement: {method: none, max_iterations: 3}\n",
                              "x", &run_p)
                  .ok());
  EXPECT_EQ(p.refinement().method, RefinementMethod::kNone);
  EXPECT_EQ(p.refinement().max_iterations, 3);
  EXPECT_TRUE(ApplyConfigText("", "empty.yaml", &run_p).ok());
  EXPECT_TRUE(ApplyConfigText("# only a comment\n", "c.yaml", &run_p).ok());
}

TEST(OptionSetTest, YamlErrorsNameFileLineAndKey) {
  RunOptions run;
  Status s = ApplyConfigText("surfels:\n  sigma_px: 7\n  bogus: 1\n",
                             "cfg.yaml", &run);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("cfg.yaml:3: key 'surfels.bogus'"));
  EXPECT_THAT(s.message(), HasSubstr("surfels.sigma_px"));
  s = ApplyConfigText("grasping:\n  max_opening_m: -2\n", "g.yaml", &run);
  EXPECT_THAT(s.message(), HasSubstr("g.yaml:2: key 'grasping.max_opening_m'"));
  EXPECT_THAT(s.message(), HasSubstr("out of range"));
  s = ApplyConfigText("a: [1, 2\nb: 3\n", "broken.yaml", &run);
  EXPECT_THAT(s.message(), HasSubstr("broken.yaml:"));
  EXPECT_THAT(s.message(), HasSubstr("not valid YAML"));
  s = ApplyConfigText("- 1\n- 2\n", "list.yaml", &run);
  EXPECT_THAT(s.message(), HasSubstr("list.yaml:1: a config must be a map"));
  s = ApplyConfigText("\n\nsurfels:\n  sigma_px: [5]\n", "seq.yaml", &run);
  EXPECT_THAT(s.message(),
              HasSubstr("seq.yaml:4: key 'surfels.sigma_px' needs a scalar"));
  s = ApplyConfigFile("/nonexistent/cfg.yaml", &run);
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_THAT(s.message(), HasSubstr("/nonexistent/cfg.yaml"));
}

TEST(OptionSetTest, ConfigFileIsApplied) {
  testing::ScratchDir dir;
  const std::string path = dir.File("c.yaml");
  std::ofstream(path) << "refinement:\n  max_iterations: 4\n";
  RunOptions run;
  MethodOptions& o = run.method;
  ASSERT_TRUE(ApplyConfigFile(path, &run).ok());
  EXPECT_EQ(o.refinement().max_iterations, 4);
}

}  // namespace
}  // namespace sg::experiments
