# The Python package `sotp` (docs/python.md): a thin Python layer (python/sotp/*.py) around the
# compiled extension `sotp._sotp` (python/src/*.cc, pybind11). After `make build` it is usable
# with PYTHONPATH=build/python; `cmake --install` puts it under SOTP_PYTHON_INSTALL_DIR.
#
# Debian's interpreter is the default: another `python3` first on PATH may lack numpy or have a
# different ABI. Override with -DPython3_EXECUTABLE=... (the extension is built for that one).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the bindings")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

set(SOTP_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")
set(SOTP_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages
    CACHE STRING "Where `cmake --install` puts the sotp Python package (relative to the prefix)")

# A few translation units, each compiling pybind11 once (the build is -j2 on two cores).
# NO_EXTRAS: no link-time optimization (it would double the link time of the extension).
pybind11_add_module(_sotp MODULE NO_EXTRAS
  src/module.cc src/common.cc src/model_bindings.cc src/plan_bindings.cc src/solve_bindings.cc
  src/problem_bindings.cc)
target_link_libraries(_sotp PRIVATE sotp_cli_config sotp_recipes sotp::examples sotp::solve)
if(TARGET sotp_models)
  target_link_libraries(_sotp PRIVATE sotp::models)
endif()
target_include_directories(_sotp PRIVATE ${PROJECT_SOURCE_DIR}/recipes)
set_target_properties(_sotp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SOTP_PYTHON_DIR}/sotp)
sotp_target_defaults(_sotp)

# The pure-Python files, copied next to the extension (configure_file re-runs when one changes).
file(GLOB SOTP_PYTHON_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/sotp
     ${CMAKE_CURRENT_SOURCE_DIR}/sotp/*.py ${CMAKE_CURRENT_SOURCE_DIR}/sotp/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/sotp/py.typed)
foreach(f ${SOTP_PYTHON_FILES})
  configure_file(sotp/${f} ${SOTP_PYTHON_DIR}/sotp/${f} COPYONLY)
  install(FILES sotp/${f} DESTINATION ${SOTP_PYTHON_INSTALL_DIR}/sotp)
endforeach()
install(TARGETS _sotp LIBRARY DESTINATION ${SOTP_PYTHON_INSTALL_DIR}/sotp)

if(SOTP_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# The cost of a Python-defined problem against its C++ twin, as a benchmark run_all.sh finds.
if(SOTP_BUILD_BENCHMARKS)
  file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/benchmarks/python/python_problem_bench
       CONTENT "#!/bin/sh\nPYTHONPATH=${SOTP_PYTHON_DIR} exec ${Python3_EXECUTABLE} \
${PROJECT_SOURCE_DIR}/benchmarks/python/python_problem_bench.py \"$@\"\n"
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                        WORLD_READ WORLD_EXECUTE)
endif()
