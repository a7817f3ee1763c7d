# Installs the build tree into a fresh prefix, then configures, builds and runs the consumer
# project against it. Run with
#   cmake -DBUILD_DIR=... -DCONSUMER_DIR=... -DWORK_DIR=... [-DCXX=...] -P run_install_test.cmake
foreach(var BUILD_DIR CONSUMER_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_install_test.cmake: ${var} is not set")
  endif()
endforeach()

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: ${step} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
if(NOT EXISTS ${prefix}/lib/cmake/sotp/sotpConfig.cmake)
  message(FATAL_ERROR "install test: no sotpConfig.cmake under ${prefix}/lib/cmake/sotp")
endif()

set(compiler_args)
if(DEFINED CXX)
  set(compiler_args -DCMAKE_CXX_COMPILER=${CXX})
endif()
if(SANITIZE)  # the package was built with the sanitizers: its consumers must link them too
  set(san "-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
  list(APPEND compiler_args "-DCMAKE_CXX_FLAGS=${san}" "-DCMAKE_EXE_LINKER_FLAGS=${san}"
       "-DCMAKE_SHARED_LINKER_FLAGS=${san}" "-DCMAKE_MODULE_LINKER_FLAGS=${san}")
endif()
run("configure consumer" ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} ${compiler_args})
run("build consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run("run consumer" ${WORK_DIR}/build/sotp_consumer)
message(STATUS "${last_output}")
if(NOT last_output MATCHES "consumer: OK")
  message(FATAL_ERROR "install test: the consumer did not report OK:\n${last_output}")
endif()

# A framework-only consumer on a view of the machine without the recipe's dependencies:
# find_package(yaml-cpp / urdfdom) are disabled, so the package must not look them up.
if(DEFINED CORE_CONSUMER_DIR)
  run("configure core consumer" ${CMAKE_COMMAND} -S ${CORE_CONSUMER_DIR} -B ${WORK_DIR}/core
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix}
      -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON -DCMAKE_DISABLE_FIND_PACKAGE_urdfdom=ON
      -DCMAKE_DISABLE_FIND_PACKAGE_Ceres=ON ${compiler_args})
  run("build core consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/core)
  run("run core consumer" ${WORK_DIR}/core/sotp_core_consumer)
  message(STATUS "${last_output}")
  if(NOT last_output MATCHES "core consumer: OK")
    message(FATAL_ERROR "install test: the core consumer did not report OK:\n${last_output}")
  endif()
endif()

# A problem plugin built against the installed package, solved by the installed `sotp solve`.
if(DEFINED PLUGIN_DIR)
  run("configure plugin" ${CMAKE_COMMAND} -S ${PLUGIN_DIR} -B ${WORK_DIR}/plugin
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} -DPLUGIN_SOURCE=${PLUGIN_SOURCE}
      ${compiler_args})
  run("build plugin" ${CMAKE_COMMAND} --build ${WORK_DIR}/plugin)
  file(WRITE ${WORK_DIR}/plugin.yaml
       "problem: {plugin: ${WORK_DIR}/plugin/libmyocp.so, name: min-time-double-integrator}\n"
       "intervals: 40\n")
  run("solve with the plugin" ${prefix}/bin/sotp solve ${WORK_DIR}/plugin.yaml
      --out ${WORK_DIR}/plugin_out)
  message(STATUS "${last_output}")
  file(READ ${WORK_DIR}/plugin_out/summary.json summary)
  string(JSON objective GET "${summary}" objective)
  string(JSON status GET "${summary}" status)
  # The plugin's analytic optimum: tf* = 2 (bang-bang); Hermite-Simpson on 40 intervals is
  # within 1e-4 of it.
  if(NOT status STREQUAL "solved" OR objective LESS 1.9998 OR objective GREATER 2.0002)
    message(FATAL_ERROR "install test: the plugin problem was not solved to tf* = 2: status "
                        "${status}, objective ${objective}")
  endif()
endif()

# The installed Python package (python/): imported from the prefix, not the build tree, it
# solves the same plugin problem.
if(DEFINED PYTHON AND DEFINED PYTHON_INSTALL_DIR AND DEFINED PLUGIN_DIR)
  set(site ${prefix}/${PYTHON_INSTALL_DIR})
  # A script file: run() passes its arguments as a list, which would split code at semicolons.
  file(WRITE ${WORK_DIR}/check_python.py
"import sotp
assert sotp.__file__.startswith('${site}'), sotp.__file__
r = sotp.solve({'problem': {'plugin': '${WORK_DIR}/plugin/libmyocp.so',
                            'name': 'min-time-double-integrator'}, 'intervals': 40})
assert r.status == 'solved' and abs(r.objective - 2) < 2e-4, r
print('python package: OK,', sotp.__file__, r)
")
  # PYTHON_ENV: the ASan runtime preload under make sanitize (CMakeLists.txt), else empty.
  run("python package" ${CMAKE_COMMAND} -E env PYTHONPATH=${site} ${PYTHON_ENV} ${PYTHON}
      ${WORK_DIR}/check_python.py)
  message(STATUS "${last_output}")
  if(NOT last_output MATCHES "python package: OK")
    message(FATAL_ERROR "install test: the Python package did not report OK:\n${last_output}")
  endif()
endif()
file(REMOVE_RECURSE ${WORK_DIR})
