# The CLI's configuration sources, relative to apps/, in one place for the two builds that
# compile them: apps/CMakeLists.txt (the sotp_cli_config library: all of them) and the config
# fuzzer, a project of its own (tests/fuzz: the parsing and validation only).
set(SOTP_CLI_PARSE_SOURCES cli/budget.cc cli/config.cc cli/output.cc cli/plan_config.cc
    cli/problem_source.cc cli/solve_setup.cc cli/transcription_choice.cc)
# The plan pipeline (plan_run) and its output files (plan_output), for the Python bindings.
set(SOTP_CLI_CONFIG_SOURCES ${SOTP_CLI_PARSE_SOURCES} cli/plan_output.cc cli/plan_run.cc)
