# Project-wide helpers: a warnings target, sg_add_library() and sg_add_test().

# Warnings for project code only; third-party headers are included as SYSTEM
# by their imported targets, so they do not drown ours.
add_library(sg_warnings INTERFACE)
target_compile_options(sg_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic>)

# sg_add_library(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates the static library sg_<name> with the alias sg::<name>. Every
# library sees the project root as its include root ("algorithms/core/...").
function(sg_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  if(NOT ARG_SOURCES)
    # A folder whose stages have not landed yet is an interface library, so
    # the dependency graph is already the final one.
    add_library(sg_${name} INTERFACE)
    add_library(sg::${name} ALIAS sg_${name})
    target_include_directories(sg_${name} INTERFACE "${PROJECT_SOURCE_DIR}")
    target_link_libraries(sg_${name} INTERFACE ${ARG_PUBLIC_DEPS})
    return()
  endif()
  add_library(sg_${name} STATIC ${ARG_SOURCES})
  add_library(sg::${name} ALIAS sg_${name})
  target_include_directories(sg_${name} PUBLIC "${PROJECT_SOURCE_DIR}")
  target_link_libraries(sg_${name} PUBLIC ${ARG_PUBLIC_DEPS}
                        PRIVATE ${ARG_PRIVATE_DEPS} sg_warnings)
  set_target_properties(sg_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

option(SG_UNITY_TESTS "Compile the test and benchmark executables as unity batches" ON)

# sg_add_test(<name> SOURCES ... LIBS ...)
# One GoogleTest executable per test folder; every TEST becomes a ctest case.
function(sg_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} sg_test_support
                        GTest::gmock_main sg_warnings)
  # Test code is glue around the libraries, which keep -O3: at -O1 a test
  # file compiles ~25 % faster (measured on four test TUs: 9.2 -> 6.8 s,
  # 8.7 -> 6.2 s, ...) and the tests spend their time in library code. The
  # later -O wins, so this overrides CMAKE_CXX_FLAGS_RELEASE's -O3 here only.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  # Unity build: each batch of up to 8 test files compiles as one TU, so
  # GoogleTest/GoogleMock, Eigen and the project headers are parsed and their
  # templates instantiated once per batch instead of once per file (6 test
  # files: 39 CPU-s separately, 9.8 s as one TU). Test files therefore must
  # not clash in their file-local names (anonymous namespaces, statics,
  # macros): give helpers names that say what they build. Always on (also
  # under ccache), so that a clash shows in every build, not only on CI;
  # SG_UNITY_TESTS=OFF compiles file by file.
  if(SG_UNITY_TESTS)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON
                          UNITY_BUILD_BATCH_SIZE 8)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "SG_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # After the discovered tests: their expected costs, so that ctest -j starts
  # the slow ones first even without cost data (tests/test_costs.cmake).
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
               "${PROJECT_SOURCE_DIR}/tests/test_costs.cmake")
endfunction()

# sg_add_benchmark(<name> SOURCES ... LIBS ...)
function(sg_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} sg_test_support
                        benchmark::benchmark sg_warnings)
  # Unity batches as for the tests (the benchmarked code is in the
  # libraries, compiled as before).
  if(SG_UNITY_TESTS)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON
                          UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()
