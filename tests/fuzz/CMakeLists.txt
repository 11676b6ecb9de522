# libFuzzer targets, one per parser family (SG_BUILD_FUZZERS=ON, clang).
# `./run fuzz [SECONDS]` runs each for SECONDS on a corpus seeded by
# make_fuzz_seeds; ctest runs each briefly on its seeds (fuzz.<name>).
# Every crasher found is a regression test in tests/datasets or
# tests/experiments, not a file here.
add_library(sg_fuzz_support STATIC fuzz_support.cc)
target_link_libraries(sg_fuzz_support PUBLIC sg::core PRIVATE sg_warnings)

add_executable(make_fuzz_seeds make_fuzz_seeds.cc)
target_link_libraries(make_fuzz_seeds PRIVATE sg::datasets sg_warnings)
# The experiment_fuzzer's seeds include the shipped configs and the
# committed report's experiment.json files, read from the source tree.
target_compile_definitions(make_fuzz_seeds PRIVATE
                           SG_FUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(SG_FUZZ_SEEDS "${CMAKE_CURRENT_BINARY_DIR}/seeds")
add_test(NAME fuzz.seeds COMMAND make_fuzz_seeds "${SG_FUZZ_SEEDS}")
set_tests_properties(fuzz.seeds PROPERTIES FIXTURES_SETUP sg_fuzz_seeds)

set(SG_FUZZERS "")
function(sg_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} sg_fuzz_support
                        sg_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # A short run on the seeds: every seed and about a thousand mutations.
  # New inputs go to a corpus of its own, so the seeds stay as generated.
  set(corpus "${CMAKE_CURRENT_BINARY_DIR}/ctest-corpus/${name}")
  file(MAKE_DIRECTORY "${corpus}")
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
                   $<TARGET_FILE:${name}> -runs=1000 -timeout=20
                   -rss_limit_mb=2048 -max_len=4096
                   "-artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ctest-"
                   "${corpus}" "${SG_FUZZ_SEEDS}/${name}")
  set_tests_properties(fuzz.${name} PROPERTIES FIXTURES_REQUIRED sg_fuzz_seeds
                       TIMEOUT 300)
  set(SG_FUZZERS ${SG_FUZZERS} ${name} PARENT_SCOPE)
endfunction()

sg_add_fuzzer(pcd_fuzzer LIBS sg::datasets)
sg_add_fuzzer(cornell_fuzzer LIBS sg::datasets)
sg_add_fuzzer(image_fuzzer LIBS sg::datasets)
sg_add_fuzzer(wrgbd_fuzzer LIBS sg::datasets)
sg_add_fuzzer(option_fuzzer LIBS sg::experiments)
sg_add_fuzzer(experiment_fuzzer LIBS sg::experiments)

# `./run fuzz` builds this target and reads the list of fuzzers.
add_custom_target(fuzzers DEPENDS make_fuzz_seeds ${SG_FUZZERS})
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/fuzzers.txt" "${SG_FUZZERS}\n")
