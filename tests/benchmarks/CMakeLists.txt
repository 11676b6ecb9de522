# Google Benchmark executables (Release), one BM_<Stage> per stage. Run all
# of them with `./run bench`, which writes JSON to out/bench/; reference
# results and the machine they were taken on are in reference/.
sg_add_benchmark(bm_frame_io SOURCES bm_frame_io.cc LIBS sg::datasets)
sg_add_benchmark(synth_benchmark SOURCES synth_benchmark.cc LIBS sg::datasets)
# The method stage by stage, the whole pipeline and its peer (PCL VCCS +
# LCCP) in one binary, on the same frames (bench_frames.h): real frames
# from ../shared/data and generated ones at 320x240, 640x480, 1280x960.
sg_add_benchmark(surfelgrasp_benchmark
  SOURCES
    bench_main.cc
    bench_frames.cc
    surfels_benchmark.cc
    grouping_benchmark.cc
    grasping_benchmark.cc
    pipeline_benchmark.cc
    pcl_peer_benchmark.cc
    depth_noise_benchmark.cc
  LIBS sg::algorithms sg::datasets ${PCL_LIBRARIES})
# PCL's headers for the peer (pcl_peer_benchmark.cc).
target_include_directories(surfelgrasp_benchmark SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(surfelgrasp_benchmark PRIVATE ${PCL_DEFINITIONS})
# The baselines (issue 9) through the registry, per osd-learn frame.
sg_add_benchmark(baselines_benchmark SOURCES baselines_benchmark.cc
                 LIBS sg::experiments sg::datasets)
