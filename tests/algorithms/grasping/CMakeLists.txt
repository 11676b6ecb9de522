# The grasp stage; grasp_test_scenes.* renders the analytic test inputs.
# sg::datasets reads the real osd-learn frames of surfel_grasp_selector_test;
# OpenCV is the reference of pixel_lab_test (cvtColor).
sg_add_test(grasping_tests
  SOURCES
    grasp_test_scenes.cc
    grasp_options_test.cc
    surfel_boundary_test.cc
    symmetric_pairs_test.cc
    shape_descriptor_test.cc
    grasp_selection_test.cc
    surfel_grasp_selector_test.cc
    cornell_eval_test.cc
    pixel_lab_test.cc
    support_protrusions_test.cc
    object_outline_test.cc
  LIBS sg::algorithms sg::eval sg::datasets opencv_core opencv_imgproc)
