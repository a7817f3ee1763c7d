# The full TP's dynamics residual: Jacobian and Hessian per call, nested-Jet AD of models::rnea
# (the implementation before) vs the structure-exploiting passes of rnea_hessian.h. A plain
# executable printing one table with the ratios; needs the internal recipe headers.
if(NOT TARGET sotp_recipes OR NOT TARGET sotp::models)
  return()
endif()
add_executable(sotp_dynamics_residual_bench dynamics_residual_bench.cc)
target_link_libraries(sotp_dynamics_residual_bench PRIVATE sotp_recipes sotp::models)
target_include_directories(sotp_dynamics_residual_bench PRIVATE
  ${PROJECT_SOURCE_DIR}/recipes/src/sotp)
sotp_target_defaults(sotp_dynamics_residual_bench)

# SOTP vs. the time-domain baseline on a case set of example paths and tolerances, one process.
find_package(yaml-cpp REQUIRED)
add_executable(sotp_baseline_bench baseline_bench.cc)
target_link_libraries(sotp_baseline_bench PRIVATE sotp_recipes sotp::models yaml-cpp)
target_compile_definitions(sotp_baseline_bench PRIVATE SOTP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sotp_target_defaults(sotp_baseline_bench)

# The whole plan on every example config, forced key-node counts and the full TP, one process.
add_executable(sotp_plan_bench plan_bench.cc)
target_link_libraries(sotp_plan_bench PRIVATE sotp_cli_config sotp_recipes sotp::models)
target_compile_definitions(sotp_plan_bench PRIVATE SOTP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sotp_target_defaults(sotp_plan_bench)
