# Tests of solvers/: options and registry, each backend's specifics, and one parameterized suite
# that runs every available backend on the same problems with known optima.
add_executable(sotp_solvers_tests
  backend_suite_test.cc
  convert_test.cc
  ipopt_test.cc
  nlopt_methods_test.cc
  options_test.cc
  slsqp_test.cc)
target_link_libraries(sotp_solvers_tests PRIVATE sotp::solvers sotp::core GTest::gtest_main)
# White-box access to the registry's stand-in for backends that are not built.
target_include_directories(sotp_solvers_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../solvers/src)
if(SOTP_WITH_IPOPT)
  target_compile_definitions(sotp_solvers_tests PRIVATE SOTP_TEST_HAVE_IPOPT)
endif()
if(SOTP_WITH_NLOPT)
  target_compile_definitions(sotp_solvers_tests PRIVATE SOTP_TEST_HAVE_NLOPT)
endif()
sotp_target_defaults(sotp_solvers_tests)
gtest_discover_tests(sotp_solvers_tests DISCOVERY_TIMEOUT 60)
