# Sec. 3.2: perceptual grouping of surfels into object hypotheses.
list(APPEND SG_ALGORITHMS_SOURCES
  grouping/adjacency_graph.cc
  grouping/container_rim.cc
  grouping/convexity.cc
  grouping/coplanarity.cc
  grouping/object_grouping.cc
  grouping/occlusion_gap.cc
  grouping/support_plane.cc
  grouping/surfel_stats.cc)
# CGAL is used by plane_fit.cc only (linear_least_squares_fitting_3). It is
# compiled apart, as an object library folded into sg::algorithms, because
# CGAL's imported target puts -frounding-math on every file that uses it:
# under that flag GCC treats each float compare/select as control flow and
# vectorises none of the per-pixel loops of the other stages. Only the link
# (not the compile flags) of CGAL reaches sg::algorithms.
add_library(sg_algorithms_cgal OBJECT grouping/plane_fit.cc)
target_include_directories(sg_algorithms_cgal PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(sg_algorithms_cgal PRIVATE sg::core CGAL::CGAL sg_warnings)
set_target_properties(sg_algorithms_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
list(APPEND SG_ALGORITHMS_SOURCES $<TARGET_OBJECTS:sg_algorithms_cgal>)
list(APPEND SG_ALGORITHMS_PRIVATE_DEPS $<LINK_ONLY:CGAL::CGAL>)
