# The system analyses (issue 10): Monte Carlo determinism under any split, lambda versus
# outer roll against the derivation.
dpcheck_add_test(test_analysis SOURCES test_monte_carlo.cpp test_lambda_attitude.cpp
                 LIBS dpcheck::analysis LABELS analysis)
