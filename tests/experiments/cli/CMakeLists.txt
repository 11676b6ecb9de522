# End-to-end tests of the `surfelgrasp` executable: each runs the built
# binary on fixtures it writes itself and checks exit codes and output.
sg_add_test(cli_tests
  SOURCES
    demo_command_test.cc
    experiment_command_test.cc
    experiment_interrupt_test.cc
    info_command_test.cc
    main_test.cc
    process_command_test.cc
    process_hostile_test.cc
    report_command_test.cc
    stream_command_test.cc
    synth_command_test.cc
  LIBS sg::datasets sg::experiments yaml-cpp)
add_dependencies(cli_tests surfelgrasp)
target_compile_definitions(cli_tests PRIVATE
  SG_CLI_BINARY="$<TARGET_FILE:surfelgrasp>")
