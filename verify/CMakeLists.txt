# The commit and dirty flag are regenerated on every build (cmake/GitInfo.cmake).
set(_git_info "${CMAKE_CURRENT_BINARY_DIR}/git_info.cpp")
add_custom_target(dpcheck_git_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${_git_info}
          -DIN=${CMAKE_CURRENT_SOURCE_DIR}/git_info.cpp.in -P ${PROJECT_SOURCE_DIR}/cmake/GitInfo.cmake
  BYPRODUCTS ${_git_info}
  COMMENT "Recording git commit for provenance")

# rapidcheck has no version macro; the Debian package version is the honest answer.
execute_process(COMMAND dpkg-query -W -f=\${Version} librapidcheck-dev
                OUTPUT_VARIABLE _rc_version RESULT_VARIABLE _rc_status ERROR_QUIET)
if(NOT _rc_status EQUAL 0 OR _rc_version STREQUAL "")
  set(_rc_version "unknown")
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)

# The requirements catalogue is compiled in; editing it re-runs CMake.
set(_req_json "${PROJECT_SOURCE_DIR}/requirements/requirements.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_req_json}")
file(READ "${_req_json}" DPCHECK_REQUIREMENTS_JSON)
configure_file(requirements_data.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/requirements_data.cpp" @ONLY)

add_library(dpcheck_verify plan.cpp run_plans.cpp candidates.cpp memo_inputs.cpp input_limits.cpp config.cpp sha256.cpp provenance.cpp requirements.cpp requirement_domain.cpp progress.cpp
                           check_memo.cpp check_lambda.cpp check_flight.cpp check_properties.cpp analyses.cpp
                           baseline.cpp run_verify.cpp run_units.cpp unit_results.cpp shard_record.cpp check_mutants.cpp
                           "${CMAKE_CURRENT_BINARY_DIR}/requirements_data.cpp" ${_git_info})
add_library(dpcheck::verify ALIAS dpcheck_verify)
add_dependencies(dpcheck_verify dpcheck_git_info)
target_link_libraries(dpcheck_verify PRIVATE OpenSSL::Crypto)
target_link_libraries(dpcheck_verify PUBLIC dpcheck::options dpcheck::text dpcheck::distribute dpcheck::oracle dpcheck::properties dpcheck::variants
                                            nlohmann_json::nlohmann_json
                                            fmt::fmt CLI11::CLI11 Eigen3::Eigen)
target_compile_definitions(dpcheck_verify PRIVATE
  DPCHECK_VERSION="${PROJECT_VERSION}"
  DPCHECK_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  DPCHECK_COMPILER_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}} -Wall -Wextra -Wpedantic$<$<BOOL:${DPCHECK_WERROR}>: -Werror>$<$<BOOL:${DPCHECK_SANITIZE}>: -fsanitize=address,undefined>"
  DPCHECK_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  DPCHECK_RAPIDCHECK_VERSION="${_rc_version}")
# The analyses behind the figures and the variant comparison.
target_sources(dpcheck_verify PRIVATE figures.cpp accuracy.cpp simulation.cpp)
target_link_libraries(dpcheck_verify PUBLIC dpcheck::variants dpcheck::properties dpcheck::reports)
target_link_libraries(dpcheck_verify PUBLIC dpcheck::mutants)
# What dpcheck merge checks of a shard record: unit invariants, configuration differences.
target_sources(dpcheck_verify PRIVATE unit_checks.cpp config_diff.cpp)
# The flight geometry (issue 10).
target_sources(dpcheck_verify PRIVATE check_system.cpp check_plans.cpp sensitivity.cpp)
target_link_libraries(dpcheck_verify PUBLIC dpcheck::analysis)
# What the reader is told (narrative/CMakeLists.txt).
target_sources(dpcheck_verify PRIVATE ${DPCHECK_NARRATIVE_SOURCES})
