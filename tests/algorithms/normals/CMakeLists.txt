sg_add_test(normals_tests
  SOURCES
    normal_edge_distance_test.cc
    normal_windows_test.cc
    organized_normals_test.cc
    pcl_agreement_test.cc
    depth_noise_estimate_test.cc
  LIBS sg::algorithms sg::datasets ${PCL_LIBRARIES})
# PCL only for the reference comparison in pcl_agreement_test.cc.
target_include_directories(normals_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(normals_tests PRIVATE ${PCL_DEFINITIONS})
