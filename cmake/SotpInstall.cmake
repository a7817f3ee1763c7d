# Install rules and the exported CMake package, so that another project can write
#   find_package(sotp REQUIRED)
#   target_link_libraries(app PRIVATE sotp::core sotp::transcription sotp::solvers)
# Included at the end of the top-level CMakeLists.txt, after every module's add_subdirectory, so
# that it sees all targets. A module may install its own library into the export set (solvers/
# does `install(TARGETS sotp_solvers EXPORT sotpTargets ...)`); a target may be in an export set
# only once, so such targets are detected in their CMakeLists.txt and skipped here.
include(CMakePackageConfigHelpers)

set(SOTP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/sotp CACHE STRING
    "Where sotpConfig.cmake is installed, relative to the prefix")

# Libraries this file installs (if they exist in this configuration), and the exported name of
# each: sotp::core, sotp::transcription, ...
set(_sotp_export_targets
  sotp_ceres_jet sotp_core sotp_transcription sotp_solvers sotp_solve sotp_examples sotp_models
  sotp_recipes_geometry sotp_recipes)

# True if the CMakeLists.txt that defines `target` installs it into sotpTargets itself.
function(_sotp_installs_itself target out)
  get_target_property(dir ${target} SOURCE_DIR)
  set(result FALSE)
  if(EXISTS ${dir}/CMakeLists.txt)
    file(READ ${dir}/CMakeLists.txt text)
    string(REGEX MATCH "install[ \t]*\\(TARGETS[^)]*[ \t\r\n]${target}[ \t\r\n)][^)]*EXPORT[ \t\r\n]+sotpTargets"
           found "${text}")
    if(found)
      set(result TRUE)
    endif()
  endif()
  set(${out} ${result} PARENT_SCOPE)
endfunction()

foreach(target IN LISTS _sotp_export_targets)
  if(NOT TARGET ${target})
    continue()
  endif()
  _sotp_installs_itself(${target} _self)
  if(_self)
    continue()
  endif()
  get_target_property(_export_name ${target} EXPORT_NAME)
  if(NOT _export_name)
    string(REGEX REPLACE "^sotp_" "" _export_name ${target})
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${_export_name})
  endif()
  install(TARGETS ${target} EXPORT sotpTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()

# examples/ has no install rule of its own for its headers.
if(TARGET sotp_examples)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()

install(EXPORT sotpTargets
  NAMESPACE sotp::
  FILE sotpTargets.cmake
  DESTINATION ${SOTP_INSTALL_CMAKEDIR})

# The static libraries carry their private link dependencies ($<LINK_ONLY:...>) into the
# export, so the package config must re-create those imported targets. Record which ones this
# build uses.
set(SOTP_CONFIG_WITH_IPOPT ${SOTP_WITH_IPOPT})
set(SOTP_CONFIG_WITH_NLOPT ${SOTP_WITH_NLOPT})
set(SOTP_CONFIG_WITH_MODELS OFF)
if(TARGET sotp_models)
  set(SOTP_CONFIG_WITH_MODELS ON)
endif()
set(SOTP_CONFIG_WITH_YAML OFF)
if(TARGET sotp_models OR TARGET sotp_recipes_geometry OR TARGET sotp_recipes)
  set(SOTP_CONFIG_WITH_YAML ON)
endif()

configure_package_config_file(
  ${PROJECT_SOURCE_DIR}/cmake/sotpConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/sotpConfig.cmake
  INSTALL_DESTINATION ${SOTP_INSTALL_CMAKEDIR})
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/cmake/sotpConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/cmake/sotpConfig.cmake
  ${PROJECT_BINARY_DIR}/cmake/sotpConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/SotpSuiteSparse.cmake
  DESTINATION ${SOTP_INSTALL_CMAKEDIR})
