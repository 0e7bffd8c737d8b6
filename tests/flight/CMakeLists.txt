# The emulator's fixed vectors and rules, and the emulator against an independent exact
# model (GMP integers) of the documented rules.
dpcheck_add_test(test_hfp SOURCES test_hfp.cpp test_hfp_model.cpp hfp_model.cpp
                 LIBS dpcheck::flight MPFR::MPFR LABELS flight)
