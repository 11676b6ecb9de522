# The whole method (algorithms/pipeline.h) on generated and hostile frames
# (part of the ASan subset of `./run test`) ...
sg_add_test(pipeline_tests
  SOURCES
    pipeline_test.cc
    pipeline_hostile_test.cc
  LIBS sg::algorithms sg::datasets sg::eval)
# ... and on the real datasets (too slow under ASan, so an executable of its
# own that the subset does not build).
sg_add_test(pipeline_data_tests
  SOURCES
    pipeline_data_test.cc
    grouping_data_test.cc
    cornell_pipeline_data_test.cc
    refinement_ablation_data_test.cc
  LIBS sg::algorithms sg::datasets sg::eval)
