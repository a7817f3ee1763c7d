# The installed package works for another project: install this build into a temporary prefix,
# build tests/install/consumer (find_package(sotp), sotp::core/transcription/solvers) against it
# and run it (block-move with Ipopt, J = 12); then a framework-only consumer
# (COMPONENTS core transcription solvers solve, SolveOcp, without yaml-cpp/urdfdom/Ceres found);
# then build the example problem plugin against it and
# solve it with the installed `sotp solve` (tf* = 2), and with the installed Python package.
# Needs a complete build, as `make test` has.
if(SOTP_WITH_IPOPT)
  add_test(NAME install_consumer
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
      -DCORE_CONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/core_consumer
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
      -DCXX=${CMAKE_CXX_COMPILER}
      -DPLUGIN_DIR=${CMAKE_CURRENT_SOURCE_DIR}/plugin
      -DPLUGIN_SOURCE=${PROJECT_SOURCE_DIR}/examples/plugin_problem/example_ocp.cc
      $<$<BOOL:${SOTP_BUILD_PYTHON}>:-DPYTHON=${Python3_EXECUTABLE}>
      $<$<BOOL:${SOTP_BUILD_PYTHON}>:-DPYTHON_INSTALL_DIR=${SOTP_PYTHON_INSTALL_DIR}>
      -DSANITIZE=${SOTP_SANITIZE}
      "-DPYTHON_ENV=${SOTP_PYTHON_SANITIZE_ENV}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
  set_tests_properties(install_consumer PROPERTIES LABELS "install" TIMEOUT 180)
endif()
