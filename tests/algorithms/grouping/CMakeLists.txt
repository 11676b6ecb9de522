sg_add_test(grouping_tests
  SOURCES
    synthetic_scene.cc
    adjacency_graph_test.cc
    container_rim_test.cc
    convexity_test.cc
    coplanarity_test.cc
    object_grouping_test.cc
    osd_grouping_test.cc
    osd_proxy.cc
    plane_fit_test.cc
    support_plane_test.cc
    surfel_stats_test.cc
  LIBS sg::algorithms sg::datasets ${PCL_LIBRARIES})
# PCL reads the real mOSD frames and estimates normals for the proxy surfels.
target_include_directories(grouping_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(grouping_tests PRIVATE ${PCL_DEFINITIONS})
