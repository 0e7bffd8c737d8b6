dpcheck_add_test(test_verify_config SOURCES test_config.cpp LIBS dpcheck::verify LABELS verify)
