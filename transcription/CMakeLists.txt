# transcription: direct collocation (trapezoidal, Hermite–Simpson separated and compressed,
# Legendre–Gauss–Radau), interpolation, error
# estimate and the mesh-refinement driver. Depends on core only.
add_library(sotp_transcription
  src/error_estimate.cc
  src/lagrange.cc
  src/mesh.cc
  src/mesh_refinement.cc
  src/methods.cc
  src/midpoint_function.cc
  src/phase_point_function.cc
  src/solution.cc
  src/transcription.cc
)
add_library(sotp::transcription ALIAS sotp_transcription)
set_target_properties(sotp_transcription PROPERTIES EXPORT_NAME transcription)
target_include_directories(sotp_transcription PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sotp_transcription PUBLIC sotp::core)
sotp_target_defaults(sotp_transcription)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
