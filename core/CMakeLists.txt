# core: the OCP model, the NLP layer and the sparse-Jacobian module.
add_library(sotp_core
  src/errors.cc
  src/nlp.cc
  src/ocp.cc
  src/sparse/pattern.cc
)
file(GLOB SOTP_CORE_EXTRA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/sparse/*.cc)
list(REMOVE_ITEM SOTP_CORE_EXTRA_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/sparse/pattern.cc)
target_sources(sotp_core PRIVATE ${SOTP_CORE_EXTRA_SOURCES})
add_library(sotp::core ALIAS sotp_core)
set_target_properties(sotp_core PROPERTIES EXPORT_NAME core OUTPUT_NAME sotp_core)
target_include_directories(sotp_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sotp_core
  PUBLIC Eigen3::Eigen sotp_ceres_jet
  PRIVATE sotp_ss::spqr sotp_ss::cholmod sotp_ss::amd sotp_ss::colamd sotp_ss::suitesparseconfig
          sotp_ss::colpack)
sotp_target_defaults(sotp_core)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
