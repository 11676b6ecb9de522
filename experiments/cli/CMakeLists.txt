# The `surfelgrasp` executable: a thin main plus one file per subcommand.
set(SG_CLI_SOURCES main.cc)
include("${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake" OPTIONAL)
add_executable(surfelgrasp ${SG_CLI_SOURCES})
target_link_libraries(surfelgrasp PRIVATE sg::experiments sg::datasets_stream
                      CLI11::CLI11 sg_warnings)
set_target_properties(surfelgrasp PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
# Unity batches of up to 5 files: every command file includes CLI11
# (header-only, ~9 s of each file's ~11 s compile at -O3: parsing and the
# code of ~2200 inline symbols), so one TU per batch instead of per file
# saves most of it. File-local names must not clash across command files.
# (report_command.cc has its own definitions, so CMake compiles it alone.)
set_target_properties(surfelgrasp PROPERTIES UNITY_BUILD ON
                      UNITY_BUILD_BATCH_SIZE 5)
# `report` / `reproduce` find paper/reported, experiments/plots and
# experiments/configs in the source tree (or $SG_SOURCE_DIR at run time).
set_source_files_properties(report_command.cc PROPERTIES
  COMPILE_DEFINITIONS SG_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
