# Surfel stage (Sec. 3.1): features, two-pass labelling, fragments,
# objective (Eq. 5-7), refiners, surfel records, the Segmenter.
list(APPEND SG_ALGORITHMS_SOURCES
  surfels/annealing_refiner.cc
  surfels/boundary_candidates.cc
  surfels/ceres_reassignment.cc
  surfels/cie_lab.cc
  surfels/ceres_refinement_fits.cc
  surfels/ceres_refiner.cc
  surfels/feature_rows.cc
  surfels/fragments.cc
  surfels/normal_split.cc
  surfels/point_features.cc
  surfels/surface_model.cc
  surfels/surfel_builder.cc
  surfels/surfel_objective.cc
  surfels/surfel_options.cc
  surfels/surfel_refiner.cc
  surfels/surfel_segmenter.cc
  surfels/two_pass_labeling.cc
  surfels/two_pass_rows.cc)
# The surface fits of the Ceres refiner (surface_model.cc only).
list(APPEND SG_ALGORITHMS_PRIVATE_DEPS Ceres::ceres)
