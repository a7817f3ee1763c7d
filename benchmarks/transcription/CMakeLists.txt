# Benchmarks of transcription/ (programs, not tests; run by `make bench`).
if(SOTP_WITH_IPOPT AND SOTP_WITH_NLOPT AND TARGET sotp::examples)
  add_executable(sotp_collocation_bench collocation_bench.cc)
  target_link_libraries(sotp_collocation_bench PRIVATE
    sotp::transcription sotp::solvers sotp::examples sotp::core)
  sotp_target_defaults(sotp_collocation_bench)
endif()
if(SOTP_WITH_IPOPT AND TARGET sotp::examples)
  add_executable(sotp_hp_refinement_bench hp_refinement_bench.cc)
  target_link_libraries(sotp_hp_refinement_bench PRIVATE
    sotp::solve sotp::transcription sotp::solvers sotp::examples sotp::core)
  sotp_target_defaults(sotp_hp_refinement_bench)
endif()
