# Tests of the `sotp` command line (solve, bench, problem plugins): the built binary is run as a
# child process on small configs, and its exit code, messages and output files are checked.
if(TARGET sotp)
  find_package(nlohmann_json REQUIRED)
  # Problem plugins that must be refused: another ABI version, a factory that throws.
  foreach(plugin bad_abi throwing)
    add_library(sotp_test_${plugin}_plugin MODULE plugins/${plugin}_plugin.cc)
    target_link_libraries(sotp_test_${plugin}_plugin PRIVATE sotp_examples)
    set_target_properties(sotp_test_${plugin}_plugin PROPERTIES
      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
    sotp_target_defaults(sotp_test_${plugin}_plugin)
  endforeach()

  add_executable(sotp_cli_tests solve_cli_test.cc bench_cli_test.cc plugin_cli_test.cc
                 hardening_cli_test.cc)
  target_link_libraries(sotp_cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
  target_include_directories(sotp_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  target_compile_definitions(sotp_cli_tests PRIVATE
    SOTP_CLI_PATH="$<TARGET_FILE:sotp>"
    SOTP_EXAMPLE_PLUGIN="$<TARGET_FILE:sotp_example_ocp>"
    SOTP_MODEL_PLUGIN="$<TARGET_FILE:sotp_rocr6>"
    SOTP_BAD_ABI_PLUGIN="$<TARGET_FILE:sotp_test_bad_abi_plugin>"
    SOTP_THROWING_PLUGIN="$<TARGET_FILE:sotp_test_throwing_plugin>"
    SOTP_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  add_dependencies(sotp_cli_tests sotp sotp_example_ocp sotp_rocr6 sotp_test_bad_abi_plugin
                   sotp_test_throwing_plugin)
  sotp_target_defaults(sotp_cli_tests)
  gtest_discover_tests(sotp_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cli" TIMEOUT 120)

  # The plan pipeline in process (apps/cli/plan_run.h).
  add_executable(sotp_plan_run_tests plan_run_test.cc)
  target_link_libraries(sotp_plan_run_tests PRIVATE sotp_cli_config GTest::gtest_main)
  sotp_target_defaults(sotp_plan_run_tests)
  gtest_discover_tests(sotp_plan_run_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cli")
endif()
