# tests for cli/: run_cli driven in-process, plus ctests of the real binary.
dpcheck_add_test(test_cli
  SOURCES test_input_validation.cpp test_cmd_variants.cpp test_cmd_oracle.cpp test_cmd_eval.cpp
          test_bad_input.cpp test_cmd_replay.cpp test_input_edges.cpp test_input_limits.cpp
  LIBS dpcheck::cli dpcheck::oracle dpcheck::variants fmt::fmt
  LABELS cli)

# eval's streaming, measured on the real binary (a child process per case).
dpcheck_add_test(test_eval_stream SOURCES test_eval_stream.cpp LABELS cli)
target_compile_definitions(test_eval_stream PRIVATE DPCHECK_EXE="$<TARGET_FILE:dpcheck>")
add_dependencies(test_eval_stream dpcheck)

set(_run_binary "${CMAKE_CURRENT_SOURCE_DIR}/run_binary.cmake")
add_test(NAME cli_binary_bad_flag_exits_2
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:dpcheck> "-DARGS=oracle;--delta;0.002;--bogus"
                 -DEXPECT_STATUS=2 -DEXPECT_EMPTY_STDOUT=ON -DEXPECT_STDERR_LINES=1
                 -DEXPECT_STDERR_REGEX=--bogus -P ${_run_binary})
add_test(NAME cli_binary_bad_value_exits_2
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:dpcheck>
                 "-DARGS=oracle;--delta;0.5;--lambda-ideal;0.041" -DEXPECT_STATUS=2
                 -DEXPECT_EMPTY_STDOUT=ON -DEXPECT_STDERR_LINES=1 "-DEXPECT_STDERR_REGEX=--delta '0.5'"
                 -P ${_run_binary})
string(REPLACE "." "\\." _version_re "${PROJECT_VERSION}")
add_test(NAME cli_binary_version
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:dpcheck> -DARGS=--version -DEXPECT_STATUS=0
                 "-DEXPECT_STDOUT_REGEX=^dpcheck ${_version_re}\n$" -DEXPECT_STDERR_LINES=0
                 -P ${_run_binary})
set_tests_properties(cli_binary_bad_flag_exits_2 cli_binary_bad_value_exits_2 cli_binary_version
                     PROPERTIES LABELS cli)

# The real binary under a pseudo-terminal (progress bar drawn). Its own executable: it needs
# the binary built and runs it, where test_cli drives run_cli in-process.
dpcheck_add_test(test_terminal SOURCES test_terminal.cpp
                 LIBS dpcheck::verify nlohmann_json::nlohmann_json LABELS cli)
target_compile_definitions(test_terminal PRIVATE DPCHECK_EXE="$<TARGET_FILE:dpcheck>")
add_dependencies(test_terminal dpcheck)
