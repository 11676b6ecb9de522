sg_add_test(surfels_tests
  SOURCES
    annealing_refiner_test.cc
    boundary_candidates_test.cc
    ceres_refiner_test.cc
    cie_lab_test.cc
    far_range_test.cc
    fast_angles_test.cc
    normal_split_test.cc
    point_features_test.cc
    surface_model_test.cc
    surfel_builder_test.cc
    surfel_objective_test.cc
    surfel_segmenter_real_test.cc
    surfel_segmenter_test.cc
    two_pass_labeling_test.cc
    two_pass_rows_test.cc
  LIBS sg::algorithms sg::datasets opencv_core opencv_imgproc)
