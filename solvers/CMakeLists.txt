# solvers: one NLP-solver interface, a registry, and the backends enabled at configure time.
add_library(sotp_solvers
  src/options.cc
  src/registry.cc
  src/solver.cc
)
add_library(sotp::solvers ALIAS sotp_solvers)
set_target_properties(sotp_solvers PROPERTIES EXPORT_NAME solvers OUTPUT_NAME sotp_solvers)
target_include_directories(sotp_solvers
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sotp_solvers PUBLIC sotp::core)
sotp_target_defaults(sotp_solvers)

# Each backend is compiled into the same library behind its option; the registry learns which
# ones exist from the SOTP_SOLVERS_HAVE_* definitions (private: nothing public depends on them).
if(SOTP_WITH_IPOPT)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
  target_sources(sotp_solvers PRIVATE
    ipopt/ipopt_options.cc
    ipopt/ipopt_solver.cc
    ipopt/ipopt_tnlp.cc)
  target_link_libraries(sotp_solvers PRIVATE PkgConfig::IPOPT)
  target_compile_definitions(sotp_solvers PRIVATE SOTP_SOLVERS_HAVE_IPOPT)
endif()

if(SOTP_WITH_NLOPT)
  find_package(NLopt REQUIRED CONFIG)
  target_sources(sotp_solvers PRIVATE
    nlopt/nlopt_problem.cc
    nlopt/nlopt_solver.cc)
  target_link_libraries(sotp_solvers PRIVATE NLopt::nlopt)
  target_compile_definitions(sotp_solvers PRIVATE SOTP_SOLVERS_HAVE_NLOPT)
endif()

# solve: the one-call driver on top of transcription and solvers (SolveOcp: transcribe, choose
# the derivatives, solve with a named backend, refine, reconstruct, estimate the error).
add_library(sotp_solve driver/ocp_solve.cc)
add_library(sotp::solve ALIAS sotp_solve)
set_target_properties(sotp_solve PROPERTIES EXPORT_NAME solve OUTPUT_NAME sotp_solve)
target_link_libraries(sotp_solve PUBLIC sotp::solvers sotp::transcription sotp::core)
sotp_target_defaults(sotp_solve)

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS sotp_solvers sotp_solve EXPORT sotpTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
