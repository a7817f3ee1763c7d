# Tests of core/: the AD scalars (user-style functors compile and differentiate for double,
# first- and second-order Jets) and the AutoDiffFunction adapter against finite differences,
# and its sparsity detection.
add_executable(sotp_core_tests scalar_test.cc sparsity_test.cc)
target_link_libraries(sotp_core_tests PRIVATE sotp::core GTest::gtest_main)
sotp_target_defaults(sotp_core_tests)
gtest_discover_tests(sotp_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "core" TIMEOUT 60)
