dpcheck_add_test(test_variants SOURCES test_registry.cpp test_runtime_routines.cpp LIBS dpcheck::variants LABELS variants)
