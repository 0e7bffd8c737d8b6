# The emulator's fixed vectors and rules, and the emulator against an independent exact
# model (GMP integers) of the documented rules.
dpcheck_add_test(test_hfp SOURCES test_hfp.cpp test_hfp_model.cpp hfp_model.cpp
                 LIBS dpcheck::flight MPFR::MPFR LABELS flight)
# The fast paths against the reference they replaced (flight/hfp_reference.hpp): 10^6 pairs
# an operation, and 10^7 in test_hfp_fast_long (label flight-long, about a minute of CPU).
dpcheck_add_test(test_hfp_fast SOURCES test_hfp_fast.cpp LIBS dpcheck::flight LABELS flight)
dpcheck_add_test(test_hfp_fast_long SOURCES test_hfp_fast.cpp LIBS dpcheck::flight
                 LABELS flight-long)
target_compile_definitions(test_hfp_fast_long PRIVATE DPCHECK_HFP_FAST_LONG)
# The short add, subtract and multiply in AVX2 lanes against the scalar operators: 10^6 pairs
# an operation and policy, and 10^7 in the long run (tests named *.long, label flight-long).
dpcheck_add_test(test_hfp_lanes SOURCES test_hfp_lanes.cpp LIBS dpcheck::flight LABELS flight)
dpcheck_add_long_run(test_hfp_lanes LABELS flight-long)
# The LOS test's stages in lanes (matrix-vector products, dot product against a limit, SQRT,
# ABVAL, UNIT, the cross product and its test) against the scalar routines: 10^6 vectors a
# stage and policy, 10^7 in the long run.
dpcheck_add_test(test_hfp_lanes_los SOURCES test_hfp_lanes_los.cpp LIBS dpcheck::flight
                 LABELS flight)
dpcheck_add_long_run(test_hfp_lanes_los LABELS flight-long)
# The long format's LOS decisions in lanes (enclosures in binary64) against the scalar routines,
# on both widths: 10^6 pairs a pipeline, 10^7 in the long run.
dpcheck_add_test(test_hfp_long_lanes SOURCES test_hfp_long_lanes.cpp LIBS dpcheck::flight
                 LABELS flight)
dpcheck_add_long_run(test_hfp_long_lanes LABELS flight-long)
# The HAL/S run-time routines, short and long (flight/halsrt.hpp), against a second, independent reading in
# exact rationals (GMP's C++ interface, libgmpxx: part of Debian's libgmp-dev).
find_library(GMPXX_LIBRARY NAMES gmpxx REQUIRED)
dpcheck_add_test(test_halsrt SOURCES test_halsrt.cpp sqrt_model.cpp test_dsqrt.cpp dsqrt_model.cpp
                 hfp_model.cpp
                 LIBS dpcheck::flight MPFR::MPFR ${GMPXX_LIBRARY} LABELS flight)
