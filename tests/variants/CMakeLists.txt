dpcheck_add_test(test_variants SOURCES test_registry.cpp test_runtime_routines.cpp LIBS dpcheck::variants LABELS variants)
# Ops::decide (the batched decision) against the loop over pairs, every entry and scalar.
dpcheck_add_test(test_decide SOURCES test_decide.cpp LIBS dpcheck::mutants LABELS variants)
