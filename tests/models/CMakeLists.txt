# Tests of the models module. Orocos KDL is a test-only reference.
find_package(orocos_kdl REQUIRED)

add_executable(sotp_models_tests
  kdl_compare_test.cc
  autodiff_test.cc
  loaders_test.cc
  rocr6_test.cc
  plugin_test.cc
)
target_link_libraries(sotp_models_tests PRIVATE sotp::models GTest::gtest_main ${orocos_kdl_LIBRARIES})
target_include_directories(sotp_models_tests PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_definitions(sotp_models_tests PRIVATE
  SOTP_ROCR6_PLUGIN_PATH="$<TARGET_FILE:sotp_rocr6>")
add_dependencies(sotp_models_tests sotp_rocr6)
sotp_target_defaults(sotp_models_tests)
gtest_discover_tests(sotp_models_tests TEST_PREFIX "models." DISCOVERY_TIMEOUT 60)

# `sotp model` (the CLI of apps/cli) against the model library.
add_test(NAME models.cli COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:sotp>
         -DPLUGIN=$<TARGET_FILE:sotp_rocr6> -DOUT=${CMAKE_CURRENT_BINARY_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
