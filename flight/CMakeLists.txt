# The flight computer's arithmetic (IBM AP-101, System/360 hexadecimal floating point) as
# scalar types. Links nothing of dpcheck's but the options: the oracle and the variants
# both stay independent of it except through the scalar interface.
add_library(dpcheck_flight hfp.cpp hfp_lanes.cpp hfp_long_lanes.cpp halsrt.cpp halsrt_long.cpp)
add_library(dpcheck::flight ALIAS dpcheck_flight)
target_link_libraries(dpcheck_flight PUBLIC dpcheck::options Eigen3::Eigen MPFR::MPFR)
# The long lanes (two instantiations of one kernel) compile on their own, beside the rest of the
# library's unity batch rather than after it: the library is on every target's path.
set_source_files_properties(hfp_long_lanes.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
