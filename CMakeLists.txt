cmake_minimum_required(VERSION 3.25)
project(sotp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # for `make lint` (clang-tidy)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SOTP_WITH_IPOPT "Build the Ipopt backend" ON)
option(SOTP_WITH_NLOPT "Build the NLopt SLSQP backend" ON)
option(SOTP_BUILD_TESTS "Build the tests" ON)
option(SOTP_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(SOTP_BUILD_PYTHON "Build the Python bindings (python/, needs pybind11 and python3-dev)" ON)
# `make sanitize`: AddressSanitizer + UndefinedBehaviorSanitizer on every target of the tree
# (and on the install test's consumers, so they link against it); any report fails the run.
option(SOTP_SANITIZE "Build with -fsanitize=address,undefined" OFF)
set(SOTP_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
if(SOTP_SANITIZE)
  add_compile_options(${SOTP_SANITIZE_FLAGS})
  add_link_options(-fsanitize=address,undefined)
  # An uninstrumented interpreter (/usr/bin/python3) can load the sanitized extension only with
  # the ASan runtime preloaded; CPython's own allocations at exit are not leaks of ours. The C++
  # runtime is preloaded after it: the interpreter does not link libstdc++, and without it ASan's
  # __cxa_throw interceptor finds no real function and aborts the first C++ exception the
  # extension throws ("CHECK failed: ... real___cxa_throw", every Python test that expects an
  # InputError).
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE SOTP_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so.6
                  OUTPUT_VARIABLE SOTP_CXX_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  # SOTP_SANITIZED: timing assertions (python/tests/test_interrupt.py) allow for the sanitizers.
  set(SOTP_PYTHON_SANITIZE_ENV LD_PRELOAD=${SOTP_ASAN_RUNTIME}:${SOTP_CXX_RUNTIME}
      ASAN_OPTIONS=detect_leaks=0 SOTP_SANITIZED=1)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(SotpHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Only ceres/jet.h is used, and it is header-only: no libceres, glog or gflags is linked.
find_path(SOTP_CERES_INCLUDE_DIR ceres/jet.h REQUIRED)
add_library(sotp_ceres_jet INTERFACE)
target_include_directories(sotp_ceres_jet SYSTEM INTERFACE ${SOTP_CERES_INCLUDE_DIR})
set_target_properties(sotp_ceres_jet PROPERTIES EXPORT_NAME ceres_jet)
find_package(PkgConfig REQUIRED)
include(SotpSuiteSparse)

add_subdirectory(core)
add_subdirectory(transcription)
add_subdirectory(solvers)
add_subdirectory(models)
add_subdirectory(recipes)
add_subdirectory(examples)
add_subdirectory(apps)

if(SOTP_BUILD_TESTS)
  enable_testing()
endif()
# Before tests/: the install test needs the interpreter and the package's install folder.
if(SOTP_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(SOTP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SOTP_BUILD_BENCHMARKS)
  # Not part of `all` (make test builds less): `make bench` builds the target sotp_benchmarks.
  add_subdirectory(benchmarks EXCLUDE_FROM_ALL)
endif()

include(SotpInstall)
