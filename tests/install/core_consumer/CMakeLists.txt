# A framework-only consumer: find_package(sotp COMPONENTS core transcription solvers solve) on a
# machine view where yaml-cpp and urdfdom cannot be found (the install test disables them), and
# SolveOcp without the robot/YAML stack.
cmake_minimum_required(VERSION 3.25)
project(sotp_core_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(sotp REQUIRED COMPONENTS core transcription solvers solve)
if(TARGET yaml-cpp OR TARGET urdfdom::urdfdom_model)
  message(FATAL_ERROR "core consumer: the recipe's dependencies were looked up")
endif()

add_executable(sotp_core_consumer main.cc)
target_link_libraries(sotp_core_consumer PRIVATE sotp::solve)
# Nothing is linked for ceres::Jet: the link line must not name libceres, glog or gflags.
get_target_property(_core_links sotp::core INTERFACE_LINK_LIBRARIES)
if(_core_links MATCHES "Ceres::|ceres\\.a|glog|gflags")
  message(FATAL_ERROR "core consumer: sotp::core links ${_core_links}")
endif()
