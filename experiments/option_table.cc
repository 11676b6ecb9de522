// The settable fields of MethodOptions (the paper's method), stage by
// stage, in the order of the structs.
#include "experiments/option_table.h"

#include <limits>

namespace sg::experiments::internal {
namespace {

// An enum field named by the stage's own Parse/Name pair (surfel_options.h),
// so the names live in one place; `type` lists them ("a|b|c").
template <typename E>
OptionField NamedEnum(const char* key, Ref<E> ref, const char* type,
                      bool (*parse)(const std::string&, E*),
                      const char* (*name)(E)) {
  OptionField f;
  f.info = {key, type, ""};
  const std::string types = type;
  f.set = [ref, parse, types](const std::string& k, const std::string& value,
                              RunOptions* o) {
    if (!parse(value, &ref(*o)))
      return ValueError(k, value, "is not one of " + types);
    return Status::Ok();
  };
  f.get_json = [ref, name](const RunOptions& o) {
    return std::string("\"") + name(ref(const_cast<RunOptions&>(o))) + "\"";
  };
  return f;
}

constexpr float kPi = 3.14159265f;

// refinement.ceres.*: the Ceres refiner (CeresRefinementOptions).
void AddCeresFields(std::vector<OptionField>* t) {
  t->push_back(Num("refinement.ceres.max_rounds",
                   SG_METHOD_OPT(surfels.refinement.ceres.max_rounds), 0,
                   1000));
  t->push_back(Num("refinement.ceres.epsilon",
                   SG_METHOD_OPT(surfels.refinement.ceres.epsilon), 0.0, 1.0));
  t->push_back(Num("refinement.ceres.min_moved_fraction",
                   SG_METHOD_OPT(surfels.refinement.ceres.min_moved_fraction),
                   0.0, 1.0));
  t->push_back(
      Num("refinement.ceres.refit_min_changed_fraction",
          SG_METHOD_OPT(surfels.refinement.ceres.refit_min_changed_fraction),
          0.0f, 1.0f));
  t->push_back(Num("refinement.ceres.max_shift_px",
                   SG_METHOD_OPT(surfels.refinement.ceres.max_shift_px), 1,
                   100));
  t->push_back(
      Bool("refinement.ceres.restrict_later_rounds",
           SG_METHOD_OPT(surfels.refinement.ceres.restrict_later_rounds)));
  t->push_back(Num("refinement.ceres.max_fit_points",
                   SG_METHOD_OPT(surfels.refinement.ceres.max_fit_points), 6,
                   100000));
  t->push_back(Num("refinement.ceres.min_fit_points",
                   SG_METHOD_OPT(surfels.refinement.ceres.min_fit_points), 6,
                   100000));
  t->push_back(Num(
      "refinement.ceres.max_solver_iterations",
      SG_METHOD_OPT(surfels.refinement.ceres.max_solver_iterations), 1, 10000));
  t->push_back(NamedEnum("refinement.ceres.loss",
                         SG_METHOD_OPT(surfels.refinement.ceres.loss),
                         "cauchy|huber", ParseRobustLoss, RobustLossName));
  t->push_back(Num("refinement.ceres.distance_scale_m",
                   SG_METHOD_OPT(surfels.refinement.ceres.distance_scale_m),
                   1e-5f, 1.0f));
  t->push_back(Num("refinement.ceres.normal_scale_rad",
                   SG_METHOD_OPT(surfels.refinement.ceres.normal_scale_rad),
                   1e-4f, kPi));
  t->push_back(Num("refinement.ceres.colour_weight",
                   SG_METHOD_OPT(surfels.refinement.ceres.colour_weight), 0.0f,
                   1e3f));
  t->push_back(Num("refinement.ceres.inlier_residual",
                   SG_METHOD_OPT(surfels.refinement.ceres.inlier_residual),
                   1e-3f, 1e3f));
  t->push_back(Num("refinement.ceres.quadric_rms_trigger",
                   SG_METHOD_OPT(surfels.refinement.ceres.quadric_rms_trigger),
                   1e-3f, 1e3f));
  t->push_back(Num("refinement.ceres.quadric_min_gain",
                   SG_METHOD_OPT(surfels.refinement.ceres.quadric_min_gain),
                   0.0f, 0.99f));
}

void AddSurfelFields(std::vector<OptionField>* t) {
  t->push_back(Num("normals.support_radius_m",
                   SG_METHOD_OPT(surfels.normals.support_radius_m), 1e-4f,
                   1.0f));
  t->push_back(Num("normals.min_half_window_px",
                   SG_METHOD_OPT(surfels.normals.min_half_window_px), 1, 100));
  t->push_back(Num("normals.max_half_window_px",
                   SG_METHOD_OPT(surfels.normals.max_half_window_px), 1, 100));
  t->push_back(Num("normals.target_noise_rad",
                   SG_METHOD_OPT(surfels.normals.target_noise_rad), 0.0f, 1.0f));
  t->push_back(Num("normals.axial_noise_per_m",
                   SG_METHOD_OPT(surfels.normals.axial_noise_per_m), 1e-6f,
                   1.0f));
  t->push_back(Bool("normals.estimate_axial_noise",
                    SG_METHOD_OPT(surfels.normals.estimate_axial_noise)));
  t->push_back(Num("normals.max_depth_change_factor",
                   SG_METHOD_OPT(surfels.normals.max_depth_change_factor),
                   1e-5f, 10.0f));
  t->push_back(Num("normals.min_valid_fraction",
                   SG_METHOD_OPT(surfels.normals.min_valid_fraction), 0.0f,
                   1.0f));
  t->push_back(Num("surfels.sigma_px", SG_METHOD_OPT(surfels.sigma_px), 1, 51));
  t->push_back(Num("surfels.min_surfel_core_px",
                   SG_METHOD_OPT(surfels.min_surfel_core_px), 0, 1000000));
  t->push_back(Bool("surfels.normal_split.enabled",
                    SG_METHOD_OPT(surfels.normal_split.enabled)));
  t->push_back(Num("surfels.normal_split.min_angle_rad",
                   SG_METHOD_OPT(surfels.normal_split.min_angle_rad), 1e-3f,
                   3.14f));
  t->push_back(Num("surfels.normal_split.max_valley_fraction",
                   SG_METHOD_OPT(surfels.normal_split.max_valley_fraction),
                   0.0f, 1.0f));
  t->push_back(Num("surfels.normal_split.min_piece_px",
                   SG_METHOD_OPT(surfels.normal_split.min_piece_px), 1,
                   1000000));
  t->push_back(Num("surfels.normal_split.max_depth",
                   SG_METHOD_OPT(surfels.normal_split.max_depth), 1, 16));
  t->push_back(Bool("surfels.normal_split.wide_crease",
                    SG_METHOD_OPT(surfels.normal_split.wide_crease)));
  t->push_back(
      Num("surfels.normal_split.wide_crease_min_angle_rad",
          SG_METHOD_OPT(surfels.normal_split.wide_crease_min_angle_rad), 1e-3f,
          3.14f));
  t->push_back(
      Num("surfels.normal_split.wide_crease_max_valley_fraction",
          SG_METHOD_OPT(surfels.normal_split.wide_crease_max_valley_fraction),
          0.0f, 1.0f));
  t->push_back(Num("surfels.comparator.threshold",
                   SG_METHOD_OPT(surfels.comparator.threshold), 1e-3f, 1e3f));
  t->push_back(Num("surfels.comparator.depth_step_per_m2",
                   SG_METHOD_OPT(surfels.comparator.depth_step_per_m2), 0.0f,
                   1.0f));
  t->push_back(Num("surfels.comparator.beta_scale_rad",
                   SG_METHOD_OPT(surfels.comparator.beta_scale_rad), 1e-5f,
                   kPi));
  t->push_back(Num("surfels.comparator.gamma_scale_rad",
                   SG_METHOD_OPT(surfels.comparator.gamma_scale_rad), 1e-5f,
                   kPi));
  t->push_back(NamedEnum(
      "refinement.method", SG_METHOD_OPT(surfels.refinement.method),
      "none|annealing|ceres", ParseRefinementMethod, RefinementMethodName));
  t->push_back(NamedEnum(
      "refinement.acceptance", SG_METHOD_OPT(surfels.refinement.acceptance),
      "improvement|metropolis", ParseAcceptanceRule, AcceptanceRuleName));
  t->push_back(Bool("refinement.pairwise_blocks",
                    SG_METHOD_OPT(surfels.refinement.pairwise_blocks)));
  t->push_back(Num("refinement.num_bins",
                   SG_METHOD_OPT(surfels.refinement.num_bins), 2, 1000));
  t->push_back(Num("refinement.epsilon",
                   SG_METHOD_OPT(surfels.refinement.epsilon), 0.0, 1e3));
  t->push_back(Num("refinement.max_iterations",
                   SG_METHOD_OPT(surfels.refinement.max_iterations), 0,
                   100000));
  t->push_back(Num("refinement.adjacency_m",
                   SG_METHOD_OPT(surfels.refinement.adjacency_m), 1e-5f, 1.0f));
  t->push_back(Num("refinement.lab_scale",
                   SG_METHOD_OPT(surfels.refinement.lab_scale), 1e-3f, 1e3f));
  t->push_back(Num("refinement.beta_scale_rad",
                   SG_METHOD_OPT(surfels.refinement.beta_scale_rad), 1e-5f,
                   kPi));
  t->push_back(Num("refinement.initial_temperature",
                   SG_METHOD_OPT(surfels.refinement.initial_temperature), 0.0,
                   1e6));
  t->push_back(Num("refinement.cooling",
                   SG_METHOD_OPT(surfels.refinement.cooling), 0.0, 1.0));
  t->push_back(Num("refinement.proposal_fraction",
                   SG_METHOD_OPT(surfels.refinement.proposal_fraction), 0.0,
                   1.0));
  t->push_back(Num("refinement.seed", SG_METHOD_OPT(surfels.refinement.seed),
                   std::uint64_t{0},
                   std::numeric_limits<std::uint64_t>::max()));
  t->push_back(Num("refinement.reference_refresh_m",
                   SG_METHOD_OPT(surfels.refinement.reference_refresh_m), 0.0f,
                   1.0f));
  t->push_back(Num("refinement.reference_refresh_rad",
                   SG_METHOD_OPT(surfels.refinement.reference_refresh_rad),
                   0.0f, kPi));
  AddCeresFields(t);
}

void AddGroupingFields(std::vector<OptionField>* t) {
  t->push_back(Num("grouping.adjacency.max_distance_m",
                   SG_METHOD_OPT(grouping.adjacency.max_distance_m), 1e-5f,
                   1.0f));
  t->push_back(Num("grouping.adjacency.window_radius_px",
                   SG_METHOD_OPT(grouping.adjacency.window_radius_px), 1, 50));
  t->push_back(Num("grouping.convexity.num_lines",
                   SG_METHOD_OPT(grouping.convexity.num_lines), 1, 1000));
  t->push_back(Num("grouping.convexity.tolerance_m",
                   SG_METHOD_OPT(grouping.convexity.tolerance_m), 0.0f, 1.0f));
  t->push_back(Num("grouping.convexity.outlier_fraction",
                   SG_METHOD_OPT(grouping.convexity.outlier_fraction), 0.0f,
                   0.5f));
  t->push_back(Num("grouping.convexity.min_section_length_m",
                   SG_METHOD_OPT(grouping.convexity.min_section_length_m), 0.0f,
                   10.0f));
  t->push_back(Bool("grouping.convexity.section_planes",
                    SG_METHOD_OPT(grouping.convexity.section_planes)));
  t->push_back(Num("grouping.convexity.min_section_plane_width_m",
                   SG_METHOD_OPT(grouping.convexity.min_section_plane_width_m),
                   0.0f, 1.0f));
  t->push_back(Bool("grouping.convexity.require_all_lines",
                    SG_METHOD_OPT(grouping.convexity.require_all_lines)));
  t->push_back(Bool("grouping.convexity.crease_sections",
                    SG_METHOD_OPT(grouping.convexity.crease_sections)));
  t->push_back(Num("grouping.convexity.min_crease_angle_rad",
                   SG_METHOD_OPT(grouping.convexity.min_crease_angle_rad), 0.0f,
                   1.5707964f));
  t->push_back(Bool("grouping.convexity.tangent_planes",
                    SG_METHOD_OPT(grouping.convexity.tangent_planes)));
  t->push_back(Num("grouping.convexity.tangent_band_m",
                   SG_METHOD_OPT(grouping.convexity.tangent_band_m), 1e-4f,
                   1.0f));
  t->push_back(Num("grouping.convexity.max_tangent_angle_rad",
                   SG_METHOD_OPT(grouping.convexity.max_tangent_angle_rad),
                   0.0f, 1.5707964f));
  t->push_back(Num("grouping.convexity.tangent_tolerance_m",
                   SG_METHOD_OPT(grouping.convexity.tangent_tolerance_m), 0.0f,
                   1.0f));
  t->push_back(Num("grouping.coplanarity.max_normal_angle_rad",
                   SG_METHOD_OPT(grouping.coplanarity.max_normal_angle_rad),
                   0.0f, kPi));
  t->push_back(Num("grouping.coplanarity.histogram_bins",
                   SG_METHOD_OPT(grouping.coplanarity.histogram_bins), 1,
                   10000));
  t->push_back(Num("grouping.coplanarity.histogram_range_m",
                   SG_METHOD_OPT(grouping.coplanarity.histogram_range_m), 1e-5f,
                   10.0f));
  t->push_back(Num("grouping.coplanarity.min_intersection",
                   SG_METHOD_OPT(grouping.coplanarity.min_intersection), 0.0f,
                   1.0f));
  t->push_back(Num("grouping.coplanarity.max_rms_increase_m",
                   SG_METHOD_OPT(grouping.coplanarity.max_rms_increase_m), 0.0f,
                   1.0f));
  t->push_back(Num("grouping.coplanarity.max_centroid_distance_m",
                   SG_METHOD_OPT(grouping.coplanarity.max_centroid_distance_m),
                   0.0f, 10.0f));
  t->push_back(Bool("grouping.coplanarity.occluded_parts",
                    SG_METHOD_OPT(grouping.coplanarity.occluded_parts)));
  t->push_back(Num("grouping.coplanarity.occluder_margin_m",
                   SG_METHOD_OPT(grouping.coplanarity.occluder_margin_m), 0.0f,
                   1.0f));
  t->push_back(Num("grouping.support.max_plane_rms_m",
                   SG_METHOD_OPT(grouping.support.max_plane_rms_m), 0.0f,
                   1.0f));
  t->push_back(Num("grouping.support.min_resting_objects",
                   SG_METHOD_OPT(grouping.support.min_resting_objects), 0,
                   1000));
  t->push_back(Num("grouping.support.background_margin_m",
                   SG_METHOD_OPT(grouping.support.background_margin_m), 0.0f,
                   10.0f));
  t->push_back(Bool("grouping.container.enabled",
                    SG_METHOD_OPT(grouping.container.enabled)));
  t->push_back(Num("grouping.container.window_radius_px",
                   SG_METHOD_OPT(grouping.container.window_radius_px), 1, 10));
  t->push_back(Num("grouping.container.min_wall_angle_rad",
                   SG_METHOD_OPT(grouping.container.min_wall_angle_rad), 0.0f,
                   1.5707964f));
  t->push_back(Num("grouping.container.occlusion_margin_m",
                   SG_METHOD_OPT(grouping.container.occlusion_margin_m), 0.0f,
                   1.0f));
  t->push_back(Num("grouping.container.min_rim_pixels",
                   SG_METHOD_OPT(grouping.container.min_rim_pixels), 3,
                   100000));
  t->push_back(Num("grouping.container.min_radius_m",
                   SG_METHOD_OPT(grouping.container.min_radius_m), 1e-4f,
                   10.0f));
  t->push_back(Num("grouping.container.max_radius_m",
                   SG_METHOD_OPT(grouping.container.max_radius_m), 1e-4f,
                   10.0f));
  t->push_back(Num("grouping.container.max_rim_rms_m",
                   SG_METHOD_OPT(grouping.container.max_rim_rms_m), 0.0f,
                   1.0f));
  t->push_back(Num("grouping.container.min_arc_angle_rad",
                   SG_METHOD_OPT(grouping.container.min_arc_angle_rad), 0.0f,
                   6.2831855f));
  t->push_back(Num("grouping.container.max_rim_height_sd_m",
                   SG_METHOD_OPT(grouping.container.max_rim_height_sd_m), 0.0f,
                   1.0f));
  t->push_back(Num("grouping.container.radius_margin_m",
                   SG_METHOD_OPT(grouping.container.radius_margin_m), 0.0f,
                   1.0f));
  t->push_back(Num("grouping.container.height_margin_m",
                   SG_METHOD_OPT(grouping.container.height_margin_m), 0.0f,
                   1.0f));
  t->push_back(Num("grouping.container.min_inside_fraction",
                   SG_METHOD_OPT(grouping.container.min_inside_fraction), 0.0f,
                   1.0f));
  t->push_back(Bool("grouping.use_coplanarity",
                    SG_METHOD_OPT(grouping.use_coplanarity)));
  t->push_back(Num("grouping.max_points_per_surfel",
                   SG_METHOD_OPT(grouping.max_points_per_surfel),
                   std::size_t{0}, std::size_t{100000000}));
  t->push_back(Num("grouping.min_surfel_points",
                   SG_METHOD_OPT(grouping.min_surfel_points), std::size_t{0},
                   std::size_t{100000000}));
}

void AddGraspFields(std::vector<OptionField>* t) {
  t->push_back(Num("grasping.max_opening_m",
                   SG_METHOD_OPT(grasping.max_opening_m), 1e-3f, 2.0f));
  t->push_back(Num("grasping.finger_width_m",
                   SG_METHOD_OPT(grasping.finger_width_m), 1e-4f, 1.0f));
  t->push_back(Num("grasping.min_width_m", SG_METHOD_OPT(grasping.min_width_m),
                   0.0f, 2.0f));
  t->push_back(Num("grasping.normal_half_window",
                   SG_METHOD_OPT(grasping.normal_half_window), 1, 100));
  t->push_back(Num("grasping.max_contour_turn_rad",
                   SG_METHOD_OPT(grasping.max_contour_turn_rad), 0.0f, kPi));
  t->push_back(Num("grasping.min_surfel_pixels",
                   SG_METHOD_OPT(grasping.min_surfel_pixels), 0, 10000000));
  t->push_back(Num("grasping.max_view_angle_rad",
                   SG_METHOD_OPT(grasping.max_view_angle_rad), 0.0f, kPi / 2));
  t->push_back(Num("grasping.max_alpha_rad",
                   SG_METHOD_OPT(grasping.max_alpha_rad), 0.0f, kPi));
  t->push_back(Num("grasping.max_beta_rad",
                   SG_METHOD_OPT(grasping.max_beta_rad), 0.0f, kPi));
  t->push_back(Bool("grasping.beta_in_tangent_plane",
                    SG_METHOD_OPT(grasping.beta_in_tangent_plane)));
  t->push_back(Num("grasping.bucket_width_rad",
                   SG_METHOD_OPT(grasping.bucket_width_rad), 1e-4f, kPi));
  t->push_back(Num("grasping.min_image_width_px",
                   SG_METHOD_OPT(grasping.min_image_width_px), 0.0f, 1000.0f));
  t->push_back(Num("grasping.patch_inner_m",
                   SG_METHOD_OPT(grasping.patch_inner_m), 0.0f, 1.0f));
  t->push_back(Num("grasping.patch_outer_m",
                   SG_METHOD_OPT(grasping.patch_outer_m), 0.0f, 1.0f));
  t->push_back(Num("grasping.collision_distance_m",
                   SG_METHOD_OPT(grasping.collision_distance_m), 0.0f, 1.0f));
  t->push_back(Num("grasping.histogram_bin_m",
                   SG_METHOD_OPT(grasping.histogram_bin_m), 1e-4f, 1.0f));
  t->push_back(Num("grasping.histogram_max_m",
                   SG_METHOD_OPT(grasping.histogram_max_m), 1e-4f, 10.0f));
  t->push_back(Num("grasping.approach_distance_m",
                   SG_METHOD_OPT(grasping.approach_distance_m), 0.0f, 10.0f));
  t->push_back(Num("grasping.rect_margin_m",
                   SG_METHOD_OPT(grasping.rect_margin_m), 0.0f, 1.0f));
  t->push_back(Num("grasping.score_scale_m",
                   SG_METHOD_OPT(grasping.score_scale_m), 1e-5f, 10.0f));
  t->push_back(Num("grasping.max_evaluated_per_object",
                   SG_METHOD_OPT(grasping.max_evaluated_per_object), 0,
                   100000000));
  t->push_back(Choice("grasping.rank_distance",
                      SG_METHOD_OPT(grasping.rank_distance),
                      {{"midpoint", GraspRankDistance::kMidpoint},
                       {"grasp_points", GraspRankDistance::kGraspPoints}}));
  t->push_back(
      Choice("grasping.descriptor_distance",
             SG_METHOD_OPT(grasping.descriptor_distance),
             {{"euclidean", DescriptorDistance::kEuclidean},
              {"depth_below", DescriptorDistance::kDepthBelowGraspPoint}}));
  t->push_back(
      Choice("grasping.top_grasp_rule", SG_METHOD_OPT(grasping.top_grasp_rule),
             {{"score", TopGraspRule::kScore},
              {"largest_object", TopGraspRule::kLargestObject},
              {"nearest_image_centre", TopGraspRule::kNearestImageCentre}}));
  t->push_back(Bool("grasping.grasp_support_minor_surfels",
                    SG_METHOD_OPT(grasping.grasp_support_minor_surfels)));
  t->push_back(Num("grasping.support_protrusion_m",
                   SG_METHOD_OPT(grasping.support_protrusion_m), 0.0f, 1.0f));
  t->push_back(Num("grasping.protrusion_min_extent_m",
                   SG_METHOD_OPT(grasping.protrusion_min_extent_m), 0.0f,
                   100.0f));
  t->push_back(Num("grasping.protrusion_noise_sigmas",
                   SG_METHOD_OPT(grasping.protrusion_noise_sigmas), 0.0f,
                   100.0f));
  t->push_back(Num("grasping.protrusion_noise_coeff_per_m",
                   SG_METHOD_OPT(grasping.protrusion_noise_coeff_per_m), 1e-6f,
                   1.0f));
  t->push_back(Bool("grasping.protrusion_include_unlabelled",
                    SG_METHOD_OPT(grasping.protrusion_include_unlabelled)));
  t->push_back(Num("grasping.protrusion_colour_lab",
                   SG_METHOD_OPT(grasping.protrusion_colour_lab), 0.0f,
                   500.0f));
  t->push_back(Num("grasping.protrusion_colour_min_height_m",
                   SG_METHOD_OPT(grasping.protrusion_colour_min_height_m),
                   -1.0f, 1.0f));
  t->push_back(Bool("grasping.grasp_object_outline",
                    SG_METHOD_OPT(grasping.grasp_object_outline)));
  t->push_back(Num("grasping.min_protrusion_pixels",
                   SG_METHOD_OPT(grasping.min_protrusion_pixels), 1, 10000000));
  t->push_back(Bool("run_grasping", SG_METHOD_OPT(run_grasping)));
}

}  // namespace

const std::vector<OptionField>& OptionFields() {
  static const std::vector<OptionField>* const fields = [] {
    auto* t = new std::vector<OptionField>;
    AddSurfelFields(t);
    AddGroupingFields(t);
    AddGraspFields(t);
    AddBaselineFields(t);
    return t;
  }();
  return *fields;
}

}  // namespace sg::experiments::internal
