# models: robot model + workspace, kinematics, dynamics, IK, loaders (DH YAML, URDF), plugins.
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SOTP_TINYXML REQUIRED IMPORTED_TARGET tinyxml)

add_library(sotp_models
  src/robot_model.cc
  src/kinematics.cc
  src/dh.cc
  src/dh_yaml.cc
  src/urdf_import.cc
  src/urdf_export.cc
  src/registry.cc
  src/plugin_loader.cc
  src/ik.cc
  src/ur5.cc
  src/puma560.cc
  plugins/rocr6/rocr6.cc
)
add_library(sotp::models ALIAS sotp_models)
set_target_properties(sotp_models PROPERTIES EXPORT_NAME models OUTPUT_NAME sotp_models)
target_include_directories(sotp_models
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${urdfdom_INCLUDE_DIRS})
if(TARGET sotp::core)
  target_link_libraries(sotp_models PUBLIC sotp::core)
else()
  target_include_directories(sotp_models PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/core/include>)
endif()
target_link_libraries(sotp_models
  PUBLIC Eigen3::Eigen sotp_ceres_jet
  PRIVATE yaml-cpp urdfdom::urdfdom_model PkgConfig::SOTP_TINYXML ${CMAKE_DL_LIBS})
sotp_target_defaults(sotp_models)

# The ROCR6 as a run-time plugin (the same model is linked into the registry as "rocr6").
add_library(sotp_rocr6 MODULE plugins/rocr6/rocr6_plugin.cc)
target_link_libraries(sotp_rocr6 PRIVATE sotp_models)
set_target_properties(sotp_rocr6 PROPERTIES
  PREFIX "lib" OUTPUT_NAME sotp_rocr6
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
sotp_target_defaults(sotp_rocr6)

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
