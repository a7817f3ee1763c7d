# Tests of transcription/: meshes and eq. 27, interpolants and the residual estimate, mesh
# refinement, multiphase assembly, derivatives of the time scaling, and measured convergence
# orders, and that the NLP's patterns hold exactly the structural nonzeros. The solving tests use
# the Ipopt backend.
if(SOTP_WITH_IPOPT AND TARGET sotp::examples)
  add_executable(sotp_transcription_tests
    accuracy_test.cc
    convergence_test.cc
    hp_refinement_test.cc
    methods_test.cc
    derivatives_test.cc
    interpolation_test.cc
    mesh_test.cc
    multiphase_test.cc
    refinement_test.cc
    sparsity_test.cc)
  target_link_libraries(sotp_transcription_tests PRIVATE
    sotp::transcription sotp::solvers sotp::solve sotp::examples sotp::core GTest::gtest_main)
  sotp_target_defaults(sotp_transcription_tests)
  gtest_discover_tests(sotp_transcription_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "transcription" TIMEOUT 120)
endif()
