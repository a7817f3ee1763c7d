# examples: the built-in optimal-control problems (also the C++ API's examples) and configs.
add_library(sotp_examples
  problems/block_move.cc
  problems/brachistochrone.cc
  problems/bryson_denham.cc
  problems/cart_pole.cc
  problems/double_integrator.cc
  problems/lq_scalar.cc
  problems/plugin_loader.cc
  problems/registry.cc
  problems/robot_arm.cc
)
add_library(sotp::examples ALIAS sotp_examples)
set_target_properties(sotp_examples PROPERTIES EXPORT_NAME examples)
target_include_directories(sotp_examples PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sotp_examples PUBLIC sotp::core PRIVATE ${CMAKE_DL_LIBS})
sotp_target_defaults(sotp_examples)

# An example problem plugin (problem_plugin.h): `problem: {plugin: build/lib/libsotp_example_ocp.so}`.
add_library(sotp_example_ocp MODULE plugin_problem/example_ocp.cc)
target_link_libraries(sotp_example_ocp PRIVATE sotp_examples)
set_target_properties(sotp_example_ocp PROPERTIES
  PREFIX "lib" OUTPUT_NAME sotp_example_ocp
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
sotp_target_defaults(sotp_example_ocp)
