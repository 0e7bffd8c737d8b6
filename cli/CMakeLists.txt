# The dpcheck command line: a library (so tests drive run_cli with string streams) and a
# thin executable. A subcommand is one cmd_<name>.cpp here plus one line in commands.hpp.
configure_file(version.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/cli/version.hpp" @ONLY)

add_library(dpcheck_cli
  run_cli.cpp
  input_validation.cpp
  json_certified.cpp
  shared_flags.cpp
  text_table.cpp
  cmd_variants.cpp
  cmd_oracle.cpp
  cmd_eval.cpp
  cmd_verify.cpp
  cmd_merge.cpp
  run_output.cpp
  cmd_replay.cpp
  pdf_print.cpp)
add_library(dpcheck::cli ALIAS dpcheck_cli)
target_include_directories(dpcheck_cli PUBLIC "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(dpcheck_cli
  PUBLIC dpcheck::options dpcheck::oracle nlohmann_json::nlohmann_json
  PRIVATE dpcheck::distribute dpcheck::variants dpcheck::verify dpcheck::reports dpcheck::properties dpcheck::mutants CLI11::CLI11 fmt::fmt Boost::headers)

add_executable(dpcheck main.cpp)
target_link_libraries(dpcheck PRIVATE dpcheck::options dpcheck::cli)
