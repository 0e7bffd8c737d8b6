include(GoogleTest)

# dpcheck_add_test(NAME SOURCES src... [LIBS lib...] [LABELS label...])
# The one place a test executable is defined and registered with CTest, so every test
# gets the same warning flags, sanitizers, GoogleTest main and discovery settings.
function(dpcheck_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE dpcheck::options GTest::gtest_main ${ARG_LIBS})
  # The test units themselves optimize less than the code they test (README, Build): they
  # are compiled on every clean build and mostly call into the libraries, which keep the
  # Release level. IEEE results do not depend on the level (no -ffast-math).
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:${DPCHECK_TEST_OPTIMIZATION}>)
  # A unity batch of one file saves nothing and would compile the file as an included one.
  list(LENGTH ARG_SOURCES _count)
  if(_count EQUAL 1)
    set_target_properties(${name} PROPERTIES UNITY_BUILD OFF)
  endif()
  # gtest_discover_tests flattens PROPERTIES, so a list of labels must keep its ';' escaped.
  string(REPLACE ";" "\\;" _labels "${ARG_LABELS}")
  # Discovery at test time keeps configure fast and lets ctest -j spread the cases.
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "${_labels}"
                       ENVIRONMENT "DPCHECK_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

# dpcheck_add_long_run(NAME LABELS label...)
# The same executable registered again for its long run: every test once more, named with
# the suffix ".long", with DPCHECK_LONG=1 in its environment (the test reads the count of
# its draws from it: tests/flight/hfp_pairs.hpp, long_run) and the given labels. One build
# serves both runs.
function(dpcheck_add_long_run name)
  cmake_parse_arguments(ARG "" "" "LABELS" ${ARGN})
  string(REPLACE ";" "\\;" _labels "${ARG_LABELS}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST TEST_SUFFIX ".long"
                       PROPERTIES LABELS "${_labels}"
                       ENVIRONMENT "DPCHECK_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                       ENVIRONMENT_MODIFICATION "DPCHECK_LONG=set:1")
endfunction()
