# The emulator's fixed vectors and rules, and the emulator against an independent exact
# model (GMP integers) of the documented rules.
dpcheck_add_test(test_hfp SOURCES test_hfp.cpp test_hfp_model.cpp hfp_model.cpp
                 LIBS dpcheck::flight MPFR::MPFR LABELS flight)
# The HAL/S run-time routines (flight/halsrt.hpp) against a second, independent reading in
# exact rationals (GMP's C++ interface, libgmpxx: part of Debian's libgmp-dev).
find_library(GMPXX_LIBRARY NAMES gmpxx REQUIRED)
dpcheck_add_test(test_halsrt SOURCES test_halsrt.cpp sqrt_model.cpp hfp_model.cpp
                 LIBS dpcheck::flight MPFR::MPFR ${GMPXX_LIBRARY} LABELS flight)
