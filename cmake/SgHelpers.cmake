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

# sg_add_test(<name> SOURCES ... LIBS ...)
# One GoogleTest executable per test folder; every TEST becomes a ctest case.
function(sg_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} sg_test_support
                        GTest::gmock_main sg_warnings)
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
endfunction()
