# A problem plugin built outside sotp against the installed package (the install test builds it
# from examples/plugin_problem/example_ocp.cc and solves its problems with the installed `sotp`).
cmake_minimum_required(VERSION 3.25)
project(sotp_plugin_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(sotp REQUIRED)

if(NOT DEFINED PLUGIN_SOURCE)
  message(FATAL_ERROR "set PLUGIN_SOURCE to the plugin's .cc file")
endif()
add_library(myocp MODULE ${PLUGIN_SOURCE})
target_link_libraries(myocp PRIVATE sotp::examples sotp::core)
set_target_properties(myocp PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                                       VISIBILITY_INLINES_HIDDEN ON)
