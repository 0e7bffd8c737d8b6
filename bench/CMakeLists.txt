# Google Benchmark target: figures next to their references, not part of the tests.
add_executable(dpcheck_bench main.cpp ratio_reporter.cpp los_inputs.cpp los_bench.cpp
                             angle_bench.cpp mpfr_c.cpp certify_bench.cpp hfp_bench.cpp mc_bench.cpp
                             truth_bench.cpp)
target_link_libraries(dpcheck_bench PRIVATE dpcheck::variants dpcheck::oracle dpcheck::analysis dpcheck::properties
                                            MPFR::MPFR
                                            benchmark::benchmark)
# The references (float, double, the plain loops) are timed as the optimizer makes them
# fastest: at -O2 GCC 12 does not vectorize the float loops, which slows the reference by
# half and would flatter every ratio against it. The rest of dpcheck builds at -O2.
target_compile_options(dpcheck_bench PRIVATE $<$<CONFIG:Release>:-O3>)
# Logged in the benchmark context so a figure always says how it was built.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bench_bt)
target_compile_definitions(dpcheck_bench PRIVATE DPCHECK_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  DPCHECK_BENCH_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bench_bt}}$<$<CONFIG:Release>: -O3>")
# Two unity batches: the loops over the variant structs (which include the variant headers,
# so touching a variant rebuilds only them) and the rest.
set_target_properties(dpcheck_bench PROPERTIES UNITY_BUILD_MODE GROUP)
set_source_files_properties(los_bench.cpp hfp_bench.cpp los_inputs.cpp PROPERTIES UNITY_GROUP variant_loops)
set_source_files_properties(main.cpp ratio_reporter.cpp angle_bench.cpp mpfr_c.cpp certify_bench.cpp mc_bench.cpp
                            truth_bench.cpp
                            PROPERTIES UNITY_GROUP other)
