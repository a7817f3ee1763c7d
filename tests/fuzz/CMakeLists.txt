# The config fuzzer as a project of its own (`make fuzz`): built with clang-14 and libFuzzer
# against an install of the Release build (find_package(sotp)), with the CLI's configuration
# sources compiled in here, instrumented for coverage and with ASan + UBSan.
#   cmake -S tests/fuzz -B build-fuzz/build -DCMAKE_CXX_COMPILER=clang++-14
#         -DCMAKE_PREFIX_PATH=<install prefix> -DSOTP_SOURCE_DIR=<source tree>
cmake_minimum_required(VERSION 3.25)
project(sotp_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the config fuzzer needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif()
if(NOT SOTP_SOURCE_DIR)
  get_filename_component(SOTP_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
endif()

find_package(sotp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)

# The CLI's parsing and validation sources, from the list the main build uses as well.
include(${SOTP_SOURCE_DIR}/apps/cli/sources.cmake)
list(TRANSFORM SOTP_CLI_PARSE_SOURCES PREPEND ${SOTP_SOURCE_DIR}/apps/)
add_executable(sotp_config_fuzzer config_fuzzer.cc ${SOTP_CLI_PARSE_SOURCES})
target_include_directories(sotp_config_fuzzer PRIVATE ${SOTP_SOURCE_DIR}/apps)
target_link_libraries(sotp_config_fuzzer PRIVATE sotp::recipes sotp::examples sotp::models
                      yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(sotp_config_fuzzer PRIVATE SOTP_SOURCE_DIR="${SOTP_SOURCE_DIR}")
set(flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
target_compile_options(sotp_config_fuzzer PRIVATE ${flags})
target_link_options(sotp_config_fuzzer PRIVATE ${flags})
