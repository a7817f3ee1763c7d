# apps: the `sotp` command-line program (subcommands plan, solve, bench, model; apps/cli) on top
# of the recipes and the framework.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)

# The `sotp plan` configuration (YAML parsing and validation into the stage options) as a
# library of its own, so that benchmarks run the example configs exactly as the tool does.
# The plan pipeline (plan_run), its output files (plan_output) and the solve setup (solve_setup)
# are here too, for the Python bindings.
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/sources.cmake)  # SOTP_CLI_CONFIG_SOURCES
add_library(sotp_cli_config STATIC ${SOTP_CLI_CONFIG_SOURCES})
target_include_directories(sotp_cli_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sotp_cli_config PUBLIC sotp_recipes sotp::examples yaml-cpp
                      nlohmann_json::nlohmann_json)
if(TARGET sotp_models)
  target_link_libraries(sotp_cli_config PUBLIC sotp::models)
endif()
sotp_target_defaults(sotp_cli_config)

# The command-line tool. Each subcommand registers itself (cli/command.h).
file(GLOB SOTP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
foreach(src ${SOTP_CLI_CONFIG_SOURCES})
  list(REMOVE_ITEM SOTP_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${src})
endforeach()
add_executable(sotp ${SOTP_CLI_SOURCES})
target_include_directories(sotp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sotp PRIVATE sotp_cli_config sotp_recipes sotp::examples yaml-cpp
                      nlohmann_json::nlohmann_json)
target_compile_definitions(sotp PRIVATE SOTP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # locates recipes/plots/plot_plan.py
# build/bin/sotp: one place in the build tree for the program, whatever folder holds its code.
set_target_properties(sotp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
if(TARGET sotp_models)
  target_link_libraries(sotp PRIVATE sotp::models)
endif()
sotp_target_defaults(sotp)
install(TARGETS sotp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
