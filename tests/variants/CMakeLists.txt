dpcheck_add_test(test_variants SOURCES test_registry.cpp LIBS dpcheck::variants LABELS variants)
